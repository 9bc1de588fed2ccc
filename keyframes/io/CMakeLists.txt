# Input and output every loader and writer of sensegraph shares (motions, robots, graphs,
# results, settings, UI scripts): the InputError with its file:line, reading an input file
# with its size limit, JSON with the line of every value, atomic writes, locale-free numbers
# and "did you mean" suggestions. It lives under keyframes/ only because keyframes/ is the
# lowest layer of the fixed top level; it depends on nothing of sensegraph.
add_library(sensegraph_io STATIC
  atomic_file.cpp
  comma_fields.cpp
  input_error.cpp
  input_file.cpp
  json_document.cpp
  json_fields.cpp
  name_suggestion.cpp
  number_text.cpp
)
target_include_directories(sensegraph_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_link_libraries(sensegraph_io PUBLIC nlohmann_json::nlohmann_json)
target_compile_features(sensegraph_io PUBLIC cxx_std_20)
