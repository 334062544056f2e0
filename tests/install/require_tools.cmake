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
