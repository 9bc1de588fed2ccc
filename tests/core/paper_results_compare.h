// results.json of `paper` without what may differ between engines and invocations of the same
// work: "execution" (engine, job counts, wall times) and each run's and the recording's own
// wall time. What the engine tests and the job-count tests compare.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "core/experiment/paper_protocol.h"
#include "core/experiment/paper_report.h"

namespace sg::test {

inline std::string comparable_paper_results(const PaperResults& r) {
  nlohmann::json j = paper_results_json(r);
  j.erase("execution");
  j["record"].erase("wall_time_s");
  const auto strip = [](nlohmann::json& runs) {
    for (nlohmann::json& run : runs) run.erase("wall_time_s");
  };
  for (nlohmann::json& c : j["conditions"])
    for (const char* k : {"open_loop", "graph", "open_loop_at_graph_tempo", "reflex"}) strip(c[k]);
  strip(j["noise"]["open_loop"]);
  strip(j["noise"]["graph"]);
  return j.dump();
}

}  // namespace sg::test
