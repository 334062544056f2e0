# What the .deb carries beside the binary and its data: the DEP-5 copyright
# file, the Debian changelog, the man page and the bash completion. The last
# two are generated from the built glint's --help (cli_docs.cmake), so they
# follow the CLI instead of being kept beside it by hand.
find_program(GLINT_HELP2MAN help2man)
if(NOT GLINT_HELP2MAN)
  message(STATUS "glint: no help2man, so no man page is built or installed (scripts/install-deps.sh installs it)")
endif()
find_program(GLINT_GZIP gzip REQUIRED)

set(docs "${CMAKE_CURRENT_BINARY_DIR}")
set(outputs "${docs}/glint.bash-completion" "${docs}/glint.h2m")
if(GLINT_HELP2MAN)
  list(APPEND outputs "${docs}/glint.1" "${docs}/glint.1.gz")
endif()
add_custom_command(
  OUTPUT ${outputs}
  COMMAND ${CMAKE_COMMAND} -DGLINT=$<TARGET_FILE:glint> -DOUT=${docs} -DVERSION=${PROJECT_VERSION}
          -DHELP2MAN=${GLINT_HELP2MAN} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_docs.cmake
  DEPENDS glint ${CMAKE_CURRENT_SOURCE_DIR}/cli_docs.cmake
  COMMENT "glint's man page and bash completion from its --help")
# gzip -9n: Debian policy's compression, with no name or time stamp.
add_custom_command(
  OUTPUT "${docs}/changelog.Debian.gz"
  COMMAND ${GLINT_GZIP} -9nc ${CMAKE_CURRENT_SOURCE_DIR}/debian/changelog > ${docs}/changelog.Debian.gz
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/debian/changelog
  COMMENT "changelog.Debian.gz")
add_custom_target(glint_packaging_docs ALL DEPENDS ${outputs} "${docs}/changelog.Debian.gz")

install(FILES debian/copyright "${docs}/changelog.Debian.gz" DESTINATION ${CMAKE_INSTALL_DOCDIR})
if(GLINT_HELP2MAN)
  install(FILES "${docs}/glint.1.gz" DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()
install(FILES "${docs}/glint.bash-completion" DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME glint)
