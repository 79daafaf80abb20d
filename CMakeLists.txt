cmake_minimum_required(VERSION 3.22)
project(polyform VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(POLYFORM_WERROR "Treat warnings in our own code as errors" ON)
set(POLYFORM_SANITIZE OFF CACHE STRING
  "Sanitizers for our own code: OFF, address (ASan + UBSan; ON means the same) or thread (TSan)")
option(POLYFORM_FUZZ "Also build the libFuzzer harnesses fuzz_<name> (clang only; scripts/fuzz.sh)" OFF)
option(POLYFORM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(POLYFORM_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(POLYFORM_PYTHON "Build the polyform Python module when pybind11 is found (build/python)" ON)

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
# Double-precision Bullet: the paper's arena spans ~250 m (see README, "Physics").
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
# The Bullet that the bit-identity tests (the golden hashes; IslandWorld and ImpulseSolver, which
# repeat Bullet's operations, against Bullet's own) were written against. Another one builds, but
# those tests may fail without a fault of ours (docs/physics.md, "Reliance on Bullet").
set(POLYFORM_BULLET_TESTED "3.24, BT_BULLET_VERSION 324, libbullet-dev 3.24+dfsg-2")
find_file(POLYFORM_BT_SCALAR_H LinearMath/btScalar.h PATHS ${BULLET_INCLUDE_DIRS} NO_DEFAULT_PATH)
set(bt_version "unknown")
if(POLYFORM_BT_SCALAR_H)
  file(STRINGS "${POLYFORM_BT_SCALAR_H}" bt_version_line REGEX "^#define BT_BULLET_VERSION [0-9]+")
  string(REGEX REPLACE "^#define BT_BULLET_VERSION ([0-9]+).*" "\\1" bt_version "${bt_version_line}")
endif()
set(bullet_package "none")
find_program(POLYFORM_DPKG_QUERY dpkg-query)
if(POLYFORM_DPKG_QUERY)
  execute_process(COMMAND "${POLYFORM_DPKG_QUERY}" -W -f=\${Version} libbullet-dev
    OUTPUT_VARIABLE bullet_package OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE dpkg_result)
  if(NOT dpkg_result EQUAL 0 OR bullet_package STREQUAL "")
    set(bullet_package "none")
  endif()
endif()
set(POLYFORM_BULLET_BUILT "${BULLET_VERSION}, BT_BULLET_VERSION ${bt_version}, libbullet-dev ${bullet_package}")
if(NOT POLYFORM_BULLET_BUILT STREQUAL POLYFORM_BULLET_TESTED)
  message(WARNING "Bullet ${POLYFORM_BULLET_BUILT}: the bit-identity tests were written against Bullet "
    "${POLYFORM_BULLET_TESTED}. polyform builds and runs with this one, but Golden.BulletHexagon and the "
    "IslandWorld and ImpulseSolver tests may fail: Bullet's arithmetic, or the operations our subclasses "
    "repeat, may differ (docs/physics.md, \"Reliance on Bullet\").")
endif()
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)

# Flags for our own targets only (third-party headers are included as SYSTEM).
add_library(polyform_warnings INTERFACE)
target_compile_options(polyform_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wconversion -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast)
if(POLYFORM_WERROR)
  target_compile_options(polyform_warnings INTERFACE -Werror)
endif()
if(POLYFORM_SANITIZE STREQUAL "address" OR POLYFORM_SANITIZE STREQUAL "ON")
  # Any undefined behaviour fails the test that meets it, not just a printed line.
  target_compile_options(polyform_warnings INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
  target_link_options(polyform_warnings INTERFACE -fsanitize=address,undefined)
elseif(POLYFORM_SANITIZE STREQUAL "thread")
  target_compile_options(polyform_warnings INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(polyform_warnings INTERFACE -fsanitize=thread)
elseif(POLYFORM_SANITIZE)
  message(FATAL_ERROR "POLYFORM_SANITIZE: expected OFF, address or thread, got ${POLYFORM_SANITIZE}")
endif()
if(POLYFORM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "POLYFORM_FUZZ needs clang (libFuzzer): configure with CXX=clang++-14")
  endif()
  target_compile_options(polyform_warnings INTERFACE -fsanitize=fuzzer-no-link,address,undefined
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(polyform_warnings INTERFACE -fsanitize=address,undefined)
endif()

# The Python module links the static libraries into a shared object: they must be
# position-independent (the same code, so the CLI and Python step identically).
if(POLYFORM_PYTHON AND (POLYFORM_SANITIZE OR POLYFORM_FUZZ))
  # An instrumented module would need the sanitizer runtime preloaded into python3; such a build
  # has no `python` test either (a build with the module can leave it out with ctest -LE python).
  message(STATUS "POLYFORM_SANITIZE / POLYFORM_FUZZ: no Python module")
  set(POLYFORM_PYTHON OFF)
endif()
if(POLYFORM_PYTHON)
  # Debian's python3, which has the numpy, pandas and pytest of scripts/install-deps.sh, rather
  # than another python3 earlier in PATH (e.g. pyenv's); -DPython3_EXECUTABLE=... chooses another.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG QUIET)
  if(pybind11_FOUND AND Python3_FOUND)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  else()
    message(STATUS "pybind11 or the Python headers not found: no Python module (scripts/install-deps.sh installs them)")
    set(POLYFORM_PYTHON OFF)
  endif()
endif()

# Where assets (robot models, fonts) are found when no path is given.
set(POLYFORM_ASSET_DIR "${CMAKE_CURRENT_SOURCE_DIR}/assets")

add_subdirectory(src)
if(POLYFORM_PYTHON)
  add_subdirectory(python)
endif()

if(POLYFORM_BUILD_TESTS AND CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
  add_subdirectory(fuzz)
endif()
if(POLYFORM_BUILD_BENCH AND CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
