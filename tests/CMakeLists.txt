find_package(GTest REQUIRED)
include(GoogleTest)
# sg_add_test(name sources... LIBS libs... [ENVIRONMENT VAR=value...]) : one gtest executable
# registered with ctest; ENVIRONMENT is set for each of its tests.
function(sg_add_test name)
  cmake_parse_arguments(ARG "" "" "LIBS;ENVIRONMENT" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE SG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # The code under test is in the libraries, built as the build type says; the test bodies
  # themselves only need -O1, which compiles them a fifth faster than -O3 (issue 12).
  if(CMAKE_BUILD_TYPE STREQUAL "Release")
    target_compile_options(${name} PRIVATE -O1)
  endif()
  if(ARG_ENVIRONMENT)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${ARG_ENVIRONMENT}")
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
