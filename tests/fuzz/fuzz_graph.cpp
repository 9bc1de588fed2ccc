// Fuzzes the graph file reader, graph_from_json(). Bad input must end in sg::InputError; a
// graph it accepts must write back and re-read to the same bytes (graph_file.h promises
// save -> load -> save is stable, and `record` followed by `replay` relies on it).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string_view>

#include "core/graph/graph_file.h"
#include "keyframes/io/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::optional<sg::MotionGraph> graph;
  try {
    graph.emplace(sg::graph_from_json(text, "fuzz.graph.json"));
  } catch (const sg::InputError&) {
    return 0;
  }
  // Outside the try: a graph we wrote ourselves must never be rejected.
  const std::string once = sg::graph_to_json(*graph);
  const std::string twice = sg::graph_to_json(sg::graph_from_json(once, "once.graph.json"));
  if (once != twice) std::abort();
  return 0;
}
