# glint installed like a tool: cmake --install into a staging prefix, then the
# installed glint checks the bundled Lambert solution from a directory with no
# source tree around, finding its data beside itself (and again after the
# prefix is moved); cpack builds the .deb with its Depends.
add_test(NAME install/staged-check
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/staged
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/staged_check.cmake)
set_tests_properties(install/staged-check PROPERTIES TIMEOUT 300 LABELS install)

add_test(NAME install/deb
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/deb
                 "-DEXPECT_DEPENDS=${GLINT_RUNTIME_PACKAGES}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/deb_package.cmake)
set_tests_properties(install/deb PROPERTIES TIMEOUT 300 LABELS install
                     SKIP_REGULAR_EXPRESSION "GLINT_SKIP:")
