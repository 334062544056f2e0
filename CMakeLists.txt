cmake_minimum_required(VERSION 3.25)
project(glint VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(GLINT_WERROR "Treat compiler warnings as errors" OFF)
add_compile_options(-Wall -Wextra)
if(GLINT_WERROR)
  add_compile_options(-Werror)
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
# user gives no --root: the source tree it was built from.
set(GLINT_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}" CACHE PATH "glint data root (cases/, shaders/, references/)")

add_subdirectory(harness)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
