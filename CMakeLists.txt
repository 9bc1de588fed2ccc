cmake_minimum_required(VERSION 3.22)
project(sensegraph VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SENSEGRAPH_WERROR "Treat compiler warnings as errors" OFF)
option(SENSEGRAPH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SENSEGRAPH_TSAN "Build with ThreadSanitizer (the threaded tests: tsan preset)" OFF)
option(SENSEGRAPH_BUILD_TESTS "Build the tests and benchmarks" ON)
# The sanitizer presets turn the benchmarks off: they measure nothing useful there, and the
# release build keeps them compiling.
option(SENSEGRAPH_BUILD_BENCHMARKS "Build tests/bench (with the tests)" ON)
option(SENSEGRAPH_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)

# -ffp-contract=off: no fused multiply-add, so a seed gives the same floating-point
# results whichever compiler flags or machine built the binary.
add_compile_options(-Wall -Wextra -ffp-contract=off)
if(SENSEGRAPH_WERROR)
  add_compile_options(-Werror)
endif()
if(SENSEGRAPH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SENSEGRAPH_TSAN)
  if(SENSEGRAPH_SANITIZE)
    message(FATAL_ERROR "ThreadSanitizer and AddressSanitizer cannot be combined")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(SENSEGRAPH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang" OR NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SENSEGRAPH_FUZZ needs clang and clang++ (libFuzzer): use the 'fuzz' preset")
  endif()
  # Every library the fuzz targets link gets coverage instrumentation (fuzzer-no-link: the
  # libFuzzer main is linked into the targets only, tests/fuzz/CMakeLists.txt) and the
  # sanitizers, so that a bug deep in a loader is both found and reported where it happens.
  # No recovery: a UBSan report must end the run, or libFuzzer would not keep the input.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  # Bounds checks in std::vector::operator[] and friends: an index off by one inside a
  # vector's capacity is invisible to ASan.
  add_compile_definitions(_GLIBCXX_ASSERTIONS)
  add_link_options(-fsanitize=address,undefined)
endif()

# A build from scratch without ccache (a CI machine, a fresh clone) compiles faster as a unity
# build: each library's files are compiled eight to a translation unit, so the heavy headers
# (Eigen, nlohmann/json, ODE, ImGui, the standard library) are parsed once per eight files
# (issue 12: a fresh clone's ASan build 622 -> 416 s). With ccache, a rebuild after a small
# change is mostly cache hits and a unity batch would recompile eight files for one, so it is
# off there.
if(CMAKE_CXX_COMPILER_LAUNCHER MATCHES "ccache" AND NOT "$ENV{CCACHE_DISABLE}")
  set(SENSEGRAPH_FROM_SCRATCH_DEFAULT OFF)
else()
  set(SENSEGRAPH_FROM_SCRATCH_DEFAULT ON)
endif()
option(SENSEGRAPH_UNITY_BUILD "Compile each target's sources in batches (unity build)"
       ${SENSEGRAPH_FROM_SCRATCH_DEFAULT})
if(SENSEGRAPH_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()

find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
# Mesh files (STL, OBJ, DAE) of foreign robots' collision and visual shapes.
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)

add_subdirectory(keyframes)
add_subdirectory(core)
add_subdirectory(render)
add_subdirectory(app)

if(SENSEGRAPH_BUILD_TESTS OR SENSEGRAPH_FUZZ)
  enable_testing()
endif()
if(SENSEGRAPH_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(SENSEGRAPH_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
