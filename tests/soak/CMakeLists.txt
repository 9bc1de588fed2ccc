# The soak (issue 6): hours of replay watching memory and speed. Run it by hand from a Release
# build (docs/reliability.md); ctest runs a 3-minute version that fails if the heap grows.
add_executable(soak_replay soak_replay.cpp)
target_link_libraries(soak_replay PRIVATE sensegraph_core)
target_compile_definitions(soak_replay PRIVATE SG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The sanitizers' allocators do not report through mallinfo2, so the check means nothing there.
if(NOT SENSEGRAPH_SANITIZE AND NOT SENSEGRAPH_TSAN)
  add_test(NAME Soak.ThreeMinutesOfRoughNoisyReplayKeepTheHeapFlat
           COMMAND soak_replay --duration 180 --every 30)
endif()
