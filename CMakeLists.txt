cmake_minimum_required(VERSION 3.25)
project(glint VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# ccache (scripts/install-deps.sh installs it): a rebuild after a pull or a
# branch switch, and the sanitize build of the same sources, reuse objects.
# Its base_dir is this tree, whatever ccache.conf says: ccache rewrites the
# paths under it to relative ones before hashing, so a clone in any folder
# (CI's fresh clone, another worktree) hits what another clone compiled. No
# hash of the working directory either (hash_dir, on by default, hashes it
# whenever -g is given, i.e. in the sanitize build): a hit's debug
# information then names the folder it was first compiled in, which only a
# debugger's source lookup would notice.
find_program(GLINT_CCACHE ccache)
if(GLINT_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER env "CCACHE_BASEDIR=${CMAKE_SOURCE_DIR}" CCACHE_NOHASHDIR=1 "${GLINT_CCACHE}")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(GLINT_WERROR "Treat compiler warnings as errors" OFF)
add_compile_options(-Wall -Wextra)
if(GLINT_WERROR)
  add_compile_options(-Werror)
endif()

# The sanitize preset: AddressSanitizer + UndefinedBehaviorSanitizer over
# everything. Debian's glslang is built without RTTI, so UBSan's vptr check
# (which needs its typeinfo) cannot link: it is left out.
option(GLINT_SANITIZE "Build with ASan and UBSan (-fno-sanitize=vptr)" OFF)
if(GLINT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()
# libFuzzer targets (fuzz/), and a bounded run of each in ctest. Needs clang;
# with another compiler the option is switched off with a note.
option(GLINT_FUZZ "Build the libFuzzer targets (clang only) and register fuzz runs in ctest" OFF)
if(GLINT_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(STATUS "glint: GLINT_FUZZ needs clang (this is ${CMAKE_CXX_COMPILER_ID}); no fuzz targets")
  set(GLINT_FUZZ OFF)
endif()
if(GLINT_FUZZ)
  # Coverage feedback for libFuzzer in every object; the fuzz executables add the driver.
  add_compile_options(-fsanitize=fuzzer-no-link)
  add_link_options(-fsanitize=fuzzer-no-link)
endif()

# Every dependency comes from Debian 12's archive (scripts/install-deps.sh).
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
find_package(Threads REQUIRED)  # glslang's package config needs Threads::Threads
find_package(glslang 12 REQUIRED CONFIG)
find_package(glm REQUIRED CONFIG)
find_package(tomlplusplus REQUIRED CONFIG)
find_package(nlohmann_json REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(fmt REQUIRED CONFIG)
find_package(PNG REQUIRED)
find_package(tinyobjloader REQUIRED CONFIG)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)  # ShaderLabWeb's .zip exports

# Where a built glint finds its bundled cases, shaders and references when the
# user gives no --root and it is not installed (an installed glint finds
# <prefix>/share/glint beside <prefix>/bin): the source tree it was built from.
set(GLINT_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}" CACHE PATH "glint data root (cases/, shaders/, references/)")

# What glint --version says it was built against: libglvnd's egl.pc, and the
# Mesa EGL driver package where dpkg knows it (Mesa ships no .pc for it).
set(GLINT_BUILD_MESA_VERSION "")
find_program(DPKG_QUERY dpkg-query)
if(DPKG_QUERY)
  execute_process(COMMAND ${DPKG_QUERY} -W "-f=\${Version}" libegl-mesa0
                  OUTPUT_VARIABLE GLINT_BUILD_MESA_VERSION ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()

# Debian 12 packages an installed glint needs that no linker sees: libepoxy
# dlopens libEGL (libglvnd) and, for a GLES context, libGLESv2 (without it
# every case aborts); libEGL loads Mesa's EGL driver, which loads llvmpipe.
# The .deb depends on these plus what dpkg-shlibdeps reads from the binary's
# NEEDED entries; install/deb-loaded-in-depends checks what a check loads.
set(GLINT_LOADED_PACKAGES libegl1 libgles2 libegl-mesa0 libgl1-mesa-dri)
set(GLINT_RECOMMENDED_PACKAGES gnuplot-nox chromium)  # glint sweep's plots; --cross-check browser

# cmake --install: glint on PATH, its data under share/glint.
include(GNUInstallDirs)
add_subdirectory(harness)
# The copyright file, the Debian changelog, the man page, the bash completion.
add_subdirectory(packaging)

install(TARGETS glint RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY cases shaders references DESTINATION ${CMAKE_INSTALL_DATADIR}/glint)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

# cpack: a Debian package (build/release: cpack -G DEB).
# The Debian revision is the top entry of packaging/debian/changelog, so the
# package's Version and its changelog agree; a new upstream version needs a
# new entry there (install/deb checks the two).
file(STRINGS packaging/debian/changelog glint_changelog_top LIMIT_COUNT 1)
if(NOT glint_changelog_top MATCHES "^glint \\(([^)-]+)-([^)]+)\\)")
  message(FATAL_ERROR "packaging/debian/changelog: the top line is not 'glint (VERSION-REVISION) ...'")
endif()
if(NOT CMAKE_MATCH_1 STREQUAL PROJECT_VERSION)
  message(WARNING "packaging/debian/changelog's top entry is ${CMAKE_MATCH_1}, the project is ${PROJECT_VERSION}: "
                  "add a changelog entry for ${PROJECT_VERSION}")
endif()
set(CPACK_DEBIAN_PACKAGE_RELEASE ${CMAKE_MATCH_2})
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME glint)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "headless conformance harness for GLSL lighting shaders")
set(CPACK_PACKAGE_DESCRIPTION "glint checks a student's GLSL lighting shaders, written for ShaderLabWeb
(WebGL 2, #version 300 es), against CPU reference implementations of five
lighting models: Lambert, Gouraud, Phong, Blinn-Phong and flat shading. Each
shader pair is validated with glslang, rendered headless on Mesa's llvmpipe
through EGL and compared, with a tolerance derived from 8-bit quantisation,
against a double-precision reference renderer; a failing check names the
known mistake or the wrong parameters that explain the image.
glint grade grades a class of submissions in isolated workers, and glint
autograder writes a Gradescope autograder around this package.")
set(CPACK_PACKAGE_CONTACT "glint maintainers <glint-maintainers@users.noreply.github.com>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION devel)
set(CPACK_STRIP_FILES ON)
# Depends: dpkg-shlibdeps on the packaged binary (each NEEDED library's package
# with the version its symbols need), plus what libEGL loads.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
string(REPLACE ";" ", " CPACK_DEBIAN_PACKAGE_DEPENDS "${GLINT_LOADED_PACKAGES}")
string(REPLACE ";" ", " CPACK_DEBIAN_PACKAGE_RECOMMENDS "${GLINT_RECOMMENDED_PACKAGES}")
include(CPack)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
  # scripts/lint.sh's clang-format check (.clang-format-files) and its baseline logic's self-test; the
  # clang-tidy half runs in scripts/test.sh, too slow for a test. ctest -L lint.
  add_test(NAME lint COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/scripts/lint.sh" --format-only --self-test)
  set_tests_properties(lint PROPERTIES LABELS lint)
endif()
if(GLINT_FUZZ)
  add_subdirectory(fuzz)
endif()
# bench/: the reference's stages under Google Benchmark (bench/run.sh runs it
# beside the whole-process bench). Built when libbenchmark-dev is present.
# Not in the sanitize build: ASan's timings measure nothing, and nothing runs it there.
find_package(benchmark CONFIG QUIET)
if(benchmark_FOUND AND NOT GLINT_SANITIZE)
  add_subdirectory(bench)
endif()
