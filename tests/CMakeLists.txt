find_package(GTest REQUIRED)
include(GoogleTest)
# The test bodies' options: the code under test is in the libraries, built as the build type
# says; the test bodies themselves only need -O1, which compiles them a fifth faster than -O3.
function(sg_test_options target)
  target_compile_definitions(${target} PRIVATE SG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(CMAKE_BUILD_TYPE STREQUAL "Release")
    target_compile_options(${target} PRIVATE -O1)
  endif()
endfunction()
# One precompiled header of what nearly every test includes (gtest, Eigen, the standard
# library), built once and reused by every test executable: parsing gtest and Eigen is about
# a third of a test file's compile (issue 12). Only where ccache is not in the way: ccache 4.7
# does not cache compiles that use a PCH without extra sloppiness settings, and with ccache a
# rebuild is mostly cache hits anyway (the same rule as SENSEGRAPH_UNITY_BUILD, top-level
# CMakeLists.txt). SENSEGRAPH_TEST_PCH=ON/OFF overrides.
option(SENSEGRAPH_TEST_PCH "Precompile the tests' common headers" ${SENSEGRAPH_FROM_SCRATCH_DEFAULT})
if(SENSEGRAPH_TEST_PCH)
  add_library(sg_test_pch OBJECT pch_anchor.cpp)
  target_link_libraries(sg_test_pch PRIVATE GTest::gtest Eigen3::Eigen)
  sg_test_options(sg_test_pch)
  target_precompile_headers(sg_test_pch PRIVATE <gtest/gtest.h> <Eigen/Core> <string> <vector>
                            <filesystem> <fstream> <cmath>)
endif()
# sg_add_test(name sources... LIBS libs... [ENVIRONMENT VAR=value...]) : one gtest executable
# registered with ctest; ENVIRONMENT is set for each of its tests.
function(sg_add_test name)
  cmake_parse_arguments(ARG "" "RESOURCE_LOCK" "LIBS;ENVIRONMENT" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  sg_test_options(${name})
  if(SENSEGRAPH_TEST_PCH)
    target_precompile_headers(${name} REUSE_FROM sg_test_pch)
  endif()
  # RESOURCE_LOCK: tests that share something of the machine's (the one-node Slurm cluster and
  # its munged) never run at the same time under ctest -j.
  if(ARG_ENVIRONMENT AND ARG_RESOURCE_LOCK)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${ARG_ENVIRONMENT}"
      RESOURCE_LOCK "${ARG_RESOURCE_LOCK}")
  elseif(ARG_ENVIRONMENT)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${ARG_ENVIRONMENT}")
  elseif(ARG_RESOURCE_LOCK)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES RESOURCE_LOCK "${ARG_RESOURCE_LOCK}")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()
add_subdirectory(keyframes)
add_subdirectory(core)
add_subdirectory(graph)
if(SENSEGRAPH_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
add_subdirectory(render)
add_subdirectory(app)
add_subdirectory(soak)
# Includes point one way between the parts (keyframes/io <- keyframes <- core/robot <- core/sim
# <- core/experiment -> core/graph; render -> core; no GL or UI under core/).
add_test(NAME IncludeLayers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_include_layers.sh ${PROJECT_SOURCE_DIR})
