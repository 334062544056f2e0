# include()d by the package tests: require_tools(TOOL... [WHY text]) sets
# have_<tool> for each and, when one is missing, prints the GLINT_SKIP line the
# tests' SKIP_REGULAR_EXPRESSION reads and sets require_tools_missing, so the
# caller can return() (a macro cannot return for it from an include).
macro(require_tools)
  cmake_parse_arguments(_rt "" "WHY" "" ${ARGN})
  set(require_tools_missing FALSE)
  foreach(_tool IN LISTS _rt_UNPARSED_ARGUMENTS)
    find_program(have_${_tool} ${_tool})
    if(NOT have_${_tool} AND NOT require_tools_missing)
      if(_rt_WHY)
        message("GLINT_SKIP: no ${_tool} (${_rt_WHY})")
      else()
        message("GLINT_SKIP: no ${_tool}")
      endif()
      set(require_tools_missing TRUE)
    endif()
  endforeach()
endmacro()

# dpkg records the path a package shipped; with merged /usr the loader may name
# it through /lib or /usr/lib, or through a symlink. spellings_dpkg_may_know(out
# PATH) sets out to PATH, its real path, and each with /usr added or removed.
function(spellings_dpkg_may_know out path)
  file(REAL_PATH "${path}" real)
  set(spellings)
  foreach(p "${path}" "${real}")
    list(APPEND spellings "${p}")
    if(p MATCHES "^/usr(/.*)$")
      list(APPEND spellings "${CMAKE_MATCH_1}")
    else()
      list(APPEND spellings "/usr${p}")
    endif()
  endforeach()
  list(REMOVE_DUPLICATES spellings)
  set(${out} "${spellings}" PARENT_SCOPE)
endfunction()
