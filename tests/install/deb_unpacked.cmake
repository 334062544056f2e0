# cmake -DWORK=<install/deb's dir> -P deb_unpacked.cmake
# The package as dpkg-deb -x leaves it in a throwaway root (install/deb did
# that into WORK/root): its glint says its version and passes the bundled
# Lambert solution, copied out of the package, with its data found in the
# package's own usr/share/glint.
set(root "${WORK}/root")
if(NOT EXISTS "${root}/usr/bin/glint")
  message(FATAL_ERROR "no ${root}/usr/bin/glint: run install/deb first (it is this test's fixture)")
endif()
set(elsewhere "${WORK}/unpacked-elsewhere")
file(REMOVE_RECURSE "${elsewhere}")
file(MAKE_DIRECTORY "${elsewhere}")
file(COPY "${root}/usr/share/glint/shaders/lambert.vert" "${root}/usr/share/glint/shaders/lambert.frag"
     DESTINATION "${elsewhere}")
include("${CMAKE_CURRENT_LIST_DIR}/installed_check.cmake")
installed_check("${root}/usr" "${elsewhere}")
