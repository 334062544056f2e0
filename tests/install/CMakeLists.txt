# glint installed like a tool: cmake --install into a staging prefix, then the
# installed glint checks the bundled Lambert solution from a directory with no
# source tree around, finding its data beside itself (and again after the
# prefix is moved).
add_test(NAME install/staged-check
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/staged
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/staged_check.cmake)
set_tests_properties(install/staged-check PROPERTIES TIMEOUT 300 LABELS install)

# The .deb: install/deb builds it with cpack and unpacks it into deb/root; the
# install/deb-* tests read that (fixture glint_deb, so ctest -R for any of
# them builds the package first).
set(deb_work ${CMAKE_CURRENT_BINARY_DIR}/deb)
# Commas: add_test would split a ;-list into separate arguments.
string(REPLACE ";" "," loaded "${GLINT_LOADED_PACKAGES}")
add_test(NAME install/deb
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK=${deb_work} -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DLOADED=${loaded} -P ${CMAKE_CURRENT_SOURCE_DIR}/deb_package.cmake)
set_tests_properties(install/deb PROPERTIES TIMEOUT 300 LABELS install FIXTURES_SETUP glint_deb
                     SKIP_REGULAR_EXPRESSION "GLINT_SKIP:")

function(glint_deb_test name script)
  add_test(NAME install/${name}
           COMMAND ${CMAKE_COMMAND} -DWORK=${deb_work} ${ARGN} -P ${CMAKE_CURRENT_SOURCE_DIR}/${script})
  set_tests_properties(install/${name} PROPERTIES TIMEOUT 300 LABELS install FIXTURES_REQUIRED glint_deb
                       SKIP_REGULAR_EXPRESSION "GLINT_SKIP:")
endfunction()
# Every NEEDED library of the packaged binary is in a package that Depends
# names (and libEGL's run-time pieces are there too) ...
glint_deb_test(deb-depends-cover-needed deb_needed.cmake -DROOT=${deb_work}/root -DMODE=depends
               -DLOADED=${loaded})
# ... and every library a real check loads (dlopen included) comes with Depends.
glint_deb_test(deb-loaded-in-depends deb_loaded.cmake)
glint_deb_test(deb-lintian deb_lintian.cmake)
glint_deb_test(deb-unpacked-check deb_unpacked.cmake)
glint_deb_test(deb-man-page man_page.cmake -DHELP2MAN=${GLINT_HELP2MAN})
glint_deb_test(deb-bash-completion completion.cmake)
