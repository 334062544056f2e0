# cmake -DWORK=<install/deb's dir> -P deb_lintian.cmake
# lintian on the package install/deb built: any error (E:) fails the test;
# warnings and the rest are printed for the log.
find_program(LINTIAN lintian)
if(NOT LINTIAN)
  message("GLINT_SKIP: no lintian (scripts/install-deps.sh installs it)")
  return()
endif()
file(GLOB deb "${WORK}/glint_*.deb")
if(NOT deb)
  message(FATAL_ERROR "no glint_*.deb in ${WORK}: run install/deb first (it is this test's fixture)")
endif()
# --fail-on error: the exit status says whether an E: tag was emitted;
# --display-info and --pedantic: every tag is shown, for the log.
execute_process(COMMAND ${LINTIAN} --fail-on error --display-info --pedantic --tag-display-limit 0 "${deb}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("lintian ${deb} (exit ${rc}):\n${out}${err}")
if(NOT rc EQUAL 0 OR out MATCHES "(^|\n)E: ")
  message(FATAL_ERROR "lintian reports errors on ${deb}")
endif()
