// The paper protocol's report: the Markdown table with our numbers beside the paper's
// (results.md) and the JSON with every run and seed (results.json).
#pragma once

// The declarations only: the full header costs seconds of compile time in every includer.
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "core/experiment/paper_protocol.h"

namespace sg {

std::string paper_results_markdown(const PaperResults& results);
nlohmann::json paper_results_json(const PaperResults& results);

}  // namespace sg
