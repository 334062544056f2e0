# glint grade over a class folder built to be hostile (issue 22): a shader
# linked to a secret file, a folder linked to another student's, a link to
# itself, a folder whose name holds ESC, a "shader" of control bytes, and a
# pair nested as an uploaded zip unpacks (issue 21, item 4).
#   cmake -DGLINT=<glint> -DSOURCE=<glint root> -DWORK=<dir> -P grade_links.cmake
file(REMOVE_RECURSE "${WORK}")
set(class "${WORK}/class")
set(secret "${WORK}/outside/shadow")
file(WRITE "${secret}" "root:SECRET-SHADOW-LINE:19000:0:99999:7:::\n")
string(ASCII 27 esc)
set(broken "${SOURCE}/tests/corpus/lambert/broken/syntax-error")

file(MAKE_DIRECTORY "${class}/alice")
file(COPY "${SOURCE}/shaders/lambert.vert" DESTINATION "${class}/alice")
file(CREATE_LINK "${secret}" "${class}/alice/lambert.frag" SYMBOLIC)
# carol's pair two folders down (rejected: a syntax error, so no GL time is spent judging it)
file(COPY "${broken}/shader.vert" "${broken}/shader.frag" DESTINATION "${class}/carol/hw3/src")
file(CREATE_LINK "carol" "${class}/bob" SYMBOLIC)
file(CREATE_LINK "loop" "${class}/loop" SYMBOLIC)
file(WRITE "${class}/esc${esc}name/README.txt" "nothing here\n")  # (no "[": it would join CMake list items)
file(COPY "${SOURCE}/shaders/lambert.vert" DESTINATION "${class}/dave")
file(WRITE "${class}/dave/lambert.frag" "void main() {}\n${esc}[2J binary\n")

execute_process(COMMAND "${GLINT}" grade "${class}" --task lambert --jobs 1 --timeout 60 --out "${WORK}/graded"
                        --root "${SOURCE}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "glint grade exited ${rc}")
endif()
if(NOT out MATCHES "6 of 6 submissions graded")
  message(FATAL_ERROR "every entry (6) must have a row")
endif()
if("${out}${err}" MATCHES "${esc}")
  message(FATAL_ERROR "a raw ESC reached the terminal")
endif()
file(READ "${WORK}/graded/summary.csv" csv)
message("${csv}")
foreach(row
    "alice,input-error,0,0,0.000,\"?lambert.frag is a symbolic link"
    "bob,input-error,0,0,0.000,\"?a symbolic link, not a folder"
    "carol,rejected,"
    "dave,input-error,0,0,0.000,\"?lambert.frag:2: not a text file \\(byte 0x1b\\)"
    "esc\\\\x1bname,input-error,0,0,0.000,\"?no shaders"
    "loop,input-error,0,0,0.000,\"?a symbolic link, not a folder")
  if(NOT csv MATCHES "\n\"?${row}")
    message(FATAL_ERROR "summary.csv has no row matching: ${row}")
  endif()
endforeach()
if(csv MATCHES "${esc}")
  message(FATAL_ERROR "a raw ESC in summary.csv")
endif()
# carol's files were found two folders down, and named as the student has them.
file(READ "${WORK}/graded/carol/output.txt" carol)
if(NOT carol MATCHES "hw3/src/shader\\.(vert|frag):[0-9]+: error")
  message(FATAL_ERROR "carol's nested pair was not checked under its own names:\n${carol}")
endif()
# Nothing of the secret anywhere glint wrote.
file(GLOB_RECURSE written "${WORK}/graded/*")
foreach(f IN LISTS written)
  file(READ "${f}" text)
  if(text MATCHES "SECRET-SHADOW")
    message(FATAL_ERROR "${f} quotes the file a link points to")
  endif()
endforeach()
