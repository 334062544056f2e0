# cmake -DGLINT=<glint> -DSOURCE=<glint root> -DWORK=<dir> -P grade_cross_check.cmake
# glint grade --cross-check browser (issue 23 target 5): two submissions on a
# root of two Lambert cases. The grade worker's one browser serves both, each
# with a page of its own: the reference solution must be cross-checked on both
# cases with none flagged; the uninitialised variable as written (--zero-init
# as-written), checked second, must be flagged on both (a browser that still
# showed the first submission's page would pass it). The
# result is in grade's summary.csv (a cross_check column), its grade.json and
# each submission's check.json.
include("${CMAKE_CURRENT_LIST_DIR}/require_chromium.cmake")
if(chromium_missing)
  return()
endif()
include("${CMAKE_CURRENT_LIST_DIR}/two_case_root.cmake")
set(subs "${WORK}/subs")
file(MAKE_DIRECTORY "${subs}/correct" "${subs}/uninitialised")
file(COPY "${SOURCE}/shaders/lambert.vert" "${SOURCE}/shaders/lambert.frag" DESTINATION "${subs}/correct")
file(COPY "${SOURCE}/shaders/lambert.vert" DESTINATION "${subs}/uninitialised")
file(COPY "${CMAKE_CURRENT_LIST_DIR}/shaders/uninitialised.frag" DESTINATION "${subs}/uninitialised")

execute_process(COMMAND "${GLINT}" grade "${subs}" --task lambert --root "${root}" --out "${WORK}/out" --timeout 60
                        --zero-init as-written --cross-check browser --jobs 1
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("grade: exit ${rc}\n${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "grade --cross-check exited ${rc}")
endif()
file(READ "${WORK}/out/summary.csv" csv)
if(NOT csv MATCHES "^submission,verdict,cases_passed,cases_total,score,cross_check,diagnosis\n")
  message(FATAL_ERROR "summary.csv has no cross_check column:\n${csv}")
endif()
if(NOT csv MATCHES "\ncorrect,pass,2,2,1.000,0 of 2 implementation-dependent,")
  message(FATAL_ERROR "the reference solution is not cross-checked clean in summary.csv:\n${csv}")
endif()
if(NOT csv MATCHES "\nuninitialised,[a-z]+,[0-9]+,2,[0-9.]+,2 of 2 implementation-dependent,")
  message(FATAL_ERROR "the uninitialised variable is not flagged on both cases in summary.csv:\n${csv}")
endif()
file(READ "${WORK}/out/grade.json" record)
if(NOT record MATCHES "\"cross_check\": *\"2 of 2 implementation-dependent\"")
  message(FATAL_ERROR "grade.json does not carry the cross-check:\n${record}")
endif()
file(READ "${WORK}/out/uninitialised/check.json" json)
string(JSON flagged GET "${json}" cases 0 cross_check implementation_dependent)
if(NOT flagged)
  message(FATAL_ERROR "uninitialised/check.json: case 0 not flagged")
endif()
if(NOT out MATCHES "cross-check \\(browser\\): 1 of 2 submissions have a case the browser shows otherwise")
  message(FATAL_ERROR "grade's summary line does not count the flagged submission:\n${out}")
endif()
