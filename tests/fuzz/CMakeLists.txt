# libFuzzer targets, one per loader (docs/fuzzing.md). Built only with SENSEGRAPH_FUZZ (the
# 'fuzz' preset), which instruments every library for coverage and ASan + UBSan; here the
# targets add libFuzzer's main.
set(SG_FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

# sg_add_fuzzer(name sources... LIBS libs... [SEEDS files...]): the target, plus a ctest test
# that runs it once over its seed corpus (tests/fuzz/corpus/<name without fuzz_>) and the SEEDS,
# test data files kept elsewhere (one copy, used by the tests too), so that an input that once
# crashed a loader stays fixed. run_corpus.sh passes the same SEEDS.
function(sg_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS;SEEDS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE SG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  string(REGEX REPLACE "^fuzz_" "" corpus ${name})
  set(seeds "")
  if(ARG_SEEDS)
    string(JOIN "," seeds ${ARG_SEEDS})
    set(seeds "-seed_inputs=${seeds}")
  endif()
  add_test(NAME ${name}_corpus
           COMMAND ${name} -runs=0 -timeout=10 -rss_limit_mb=2048 ${seeds} ${SG_FUZZ_CORPUS}/${corpus})
  add_dependencies(fuzz_targets ${name})
endfunction()

add_custom_target(fuzz_targets)
sg_add_fuzzer(fuzz_motion fuzz_motion.cpp LIBS sensegraph_core)
sg_add_fuzzer(fuzz_webots_motion fuzz_webots_motion.cpp LIBS sensegraph_core)
sg_add_fuzzer(fuzz_robot_urdf fuzz_robot_urdf.cpp LIBS sensegraph_core
              SEEDS ${PROJECT_SOURCE_DIR}/tests/core/data/two_links.urdf)
sg_add_fuzzer(fuzz_robot_side_file fuzz_robot_side_file.cpp LIBS sensegraph_core)
sg_add_fuzzer(fuzz_graph fuzz_graph.cpp LIBS sensegraph_core)
sg_add_fuzzer(fuzz_condition fuzz_condition.cpp LIBS sensegraph_core)
# The script parser needs nothing but keyframes/; linking sensegraph_gui would drag the
# renderer (OSMesa, Graphviz, cairo) into the fuzz build for no coverage gain.
sg_add_fuzzer(fuzz_ui_script fuzz_ui_script.cpp ${PROJECT_SOURCE_DIR}/app/gui/ui_script.cpp
              ${PROJECT_SOURCE_DIR}/app/gui/key_chord.cpp
              ${PROJECT_SOURCE_DIR}/app/gui/mouse_action.cpp LIBS sensegraph_keyframes)
