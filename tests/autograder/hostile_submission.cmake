# The generated run_autograder (run as root on Gradescope) against submissions
# that link out of themselves, and one that arrives nested (issue 22; issue 21,
# item 4). results.json must refuse the links without a byte of what they
# point to, and grade the nested pair.
#   cmake -DGLINT=<glint> -DSOURCE=<glint root> -DWORK=<dir> -P hostile_submission.cmake
cmake_policy(SET CMP0054 NEW)
file(REMOVE_RECURSE "${WORK}")
set(source "${WORK}/source")
execute_process(COMMAND "${GLINT}" autograder --task lambert --out "${source}" --timeout 120 --scripts-only RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "glint autograder exited ${rc}")
endif()
set(secret "${WORK}/outside/shadow")
file(WRITE "${secret}" "root:SECRET-SHADOW-LINE:19000:0:99999:7:::\n")

# run(NAME): runs run_autograder on WORK/NAME/autograder/submission (already filled).
function(run name)
  set(root "${WORK}/${name}/autograder")
  file(MAKE_DIRECTORY "${root}/results")
  execute_process(COMMAND ${CMAKE_COMMAND} -E env "AUTOGRADER_ROOT=${root}" "GLINT=${GLINT}" --unset=GLINT_MESHES
                          bash "${source}/run_autograder"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT EXISTS "${root}/results/results.json")
    message(FATAL_ERROR "${name}: run_autograder exited ${rc} or wrote no results.json:\n${out}${err}")
  endif()
  file(READ "${root}/results/results.json" json)
  string(JSON score GET "${json}" score)
  string(JSON output GET "${json}" output)
  message("${name}: score ${score}: ${output}")
  file(GLOB_RECURSE written "${root}/results/*")
  foreach(f IN LISTS written)
    file(READ "${f}" text)
    if(text MATCHES "SECRET-SHADOW" OR text MATCHES "GLINT_SUBMISSION|AUTOGRADER_ROOT=")
      message(FATAL_ERROR "${name}: ${f} quotes a file a link points to")
    endif()
  endforeach()
  set(score "${score}" PARENT_SCOPE)
  set(output "${output}" PARENT_SCOPE)
  set(json "${json}" PARENT_SCOPE)
endfunction()

set(sub "${WORK}/linked/autograder/submission")
file(COPY "${SOURCE}/shaders/lambert.vert" DESTINATION "${sub}")
file(CREATE_LINK "${secret}" "${sub}/lambert.frag" SYMBOLIC)
run(linked)
if(NOT score EQUAL 0 OR NOT output MATCHES "lambert.frag is a symbolic link")
  message(FATAL_ERROR "linked: expected score 0 and the link named")
endif()

# The worker's own environment, as /proc/self/environ gives it to whoever reads it.
set(sub "${WORK}/environ/autograder/submission")
file(COPY "${SOURCE}/shaders/lambert.vert" DESTINATION "${sub}/hw3")
file(CREATE_LINK "/proc/self/environ" "${sub}/hw3/lambert.frag" SYMBOLIC)
run(environ)
if(NOT score EQUAL 0 OR NOT output MATCHES "hw3/lambert.frag is a symbolic link")
  message(FATAL_ERROR "environ: expected score 0 and the link named")
endif()

# As an uploaded zip unpacks: the pair two folders down, beside a Mac's __MACOSX.
set(sub "${WORK}/nested/autograder/submission")
file(COPY "${SOURCE}/shaders/lambert.vert" "${SOURCE}/shaders/lambert.frag" DESTINATION "${sub}/hw3/shaders")
file(WRITE "${sub}/__MACOSX/hw3/shaders/._lambert.vert" "resource fork\n")
run(nested)
string(JSON ntests LENGTH "${json}" tests)
if(NOT ntests GREATER 5 OR score EQUAL 0 OR NOT output MATCHES "PASS")
  message(FATAL_ERROR "nested: expected the nested pair graded and passing, got ${ntests} tests, score ${score}")
endif()
