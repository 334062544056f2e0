# cmake -DBUILD_DIR=<build tree> -DWORK=<dir> -DSOURCE=<source tree> -DLOADED=<pkg,...> -P deb_package.cmake
# cpack -G DEB into WORK, then dpkg-deb -x into WORK/root, where the other
# install/deb-* tests read it (this test is their fixture). The package must
# hold the binary (stripped), the data, the copyright file, the changelog and
# the completion (install/deb-man-page looks for the man page); its Version
# must be the changelog's top entry, and its Depends must name what is loaded
# at run time, which no linker sees (LOADED: libEGL and libGLESv2, which
# libepoxy dlopens, Mesa's EGL driver, llvmpipe).
cmake_policy(SET CMP0057 NEW)  # IN_LIST
find_program(DPKG_DEB dpkg-deb)
if(NOT DPKG_DEB)
  message("GLINT_SKIP: no dpkg-deb (not a Debian machine)")
  return()
endif()
string(REPLACE "," ";" LOADED "${LOADED}")
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND cpack -G DEB -B "${WORK}" --config "${BUILD_DIR}/CPackConfig.cmake"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cpack failed (${rc}):\n${out}${err}")
endif()
file(GLOB debs "${WORK}/glint_*.deb")
list(LENGTH debs n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "expected one glint_*.deb in ${WORK}, found ${n}:\n${out}")
endif()
execute_process(COMMAND ${DPKG_DEB} -I "${debs}" OUTPUT_VARIABLE info)
execute_process(COMMAND ${DPKG_DEB} -f "${debs}" Version OUTPUT_VARIABLE version OUTPUT_STRIP_TRAILING_WHITESPACE)
execute_process(COMMAND ${DPKG_DEB} -f "${debs}" Depends OUTPUT_VARIABLE depends_field OUTPUT_STRIP_TRAILING_WHITESPACE)
execute_process(COMMAND ${DPKG_DEB} -c "${debs}" OUTPUT_VARIABLE listing)
message("${debs}\n${info}")

# "libc6 (>= 2.34), libegl-mesa0" -> libc6;libegl-mesa0 (alternatives too).
string(REGEX REPLACE "\\([^)]*\\)" "" names "${depends_field}")
string(REGEX REPLACE "[ ]*[,|][ ]*" ";" names "${names}")
string(STRIP "${names}" names)
foreach(p IN LISTS LOADED)
  if(NOT p IN_LIST names)
    message(FATAL_ERROR "the package does not depend on ${p}, loaded at run time:\nDepends: ${depends_field}")
  endif()
endforeach()

file(STRINGS "${SOURCE}/packaging/debian/changelog" top LIMIT_COUNT 1)
if(NOT top MATCHES "^glint \\(([^)]+)\\)" OR NOT CMAKE_MATCH_1 STREQUAL version)
  message(FATAL_ERROR "the package's Version ${version} is not the changelog's top entry: ${top}")
endif()

foreach(f ./usr/bin/glint ./usr/share/glint/cases/phong/sphere-fine.toml ./usr/share/glint/shaders/phong.frag
          ./usr/share/glint/references/phong/sphere-fine.png ./usr/share/doc/glint/copyright
          ./usr/share/doc/glint/changelog.Debian.gz ./usr/share/bash-completion/completions/glint)
  string(FIND "${listing}" " ${f}\n" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the package lacks ${f}:\n${listing}")
  endif()
endforeach()

set(root "${WORK}/root")
execute_process(COMMAND ${DPKG_DEB} -x "${debs}" "${root}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "dpkg-deb -x ${debs} exited ${rc}")
endif()
# A stripped binary has no symbol table (.symtab); readelf -S lists the sections.
execute_process(COMMAND readelf -S --wide "${root}/usr/bin/glint" OUTPUT_VARIABLE sections RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR sections MATCHES "\\.symtab" OR sections MATCHES "\\.debug_")
  message(FATAL_ERROR "usr/bin/glint in the package is not stripped (readelf -S exited ${rc}):\n${sections}")
endif()
# Policy: gzip -9n compressed changelog, an exact copy of the source's.
execute_process(COMMAND gzip -dc "${root}/usr/share/doc/glint/changelog.Debian.gz" OUTPUT_VARIABLE changelog
                RESULT_VARIABLE rc)
file(READ "${SOURCE}/packaging/debian/changelog" expected_changelog)
if(NOT rc EQUAL 0 OR NOT changelog STREQUAL expected_changelog)
  message(FATAL_ERROR "usr/share/doc/glint/changelog.Debian.gz is not packaging/debian/changelog, gzipped")
endif()
message("unpacked into ${root}")
