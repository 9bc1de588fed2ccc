#include "render/velocity_results.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "keyframes/io/json_fields.h"

namespace sg {

namespace {

// Reads the fields the plots need (results.json holds more: the others are not checked) and
// names the failing value on error.
VelocityRun read_run(const JsonField& field) {
  const JsonObject p =
      field.object("a run object").with_prefix(field.prefix() + field.name() + ": ");
  VelocityRun r;
  r.mode = p.get("mode").string();
  r.seed = p.get("seed").unsigned_integer();
  r.ok = p.boolean_or("ok", true);
  r.duration_s = p.get("duration_s").number();
  r.mean_velocity_cm_s = p.get("mean_velocity_cm_s").number();
  r.sample_period_s = p.get("sample_period_s").number(NumberRange::positive());
  r.velocity_cm_s = p.get("velocity_cm_s").array("an array of numbers").numbers();
  return r;
}

std::vector<VelocityRun> read_runs(const JsonField& field) {
  const JsonArray a = field.array("an array of runs");
  std::vector<VelocityRun> out;
  for (std::size_t i = 0; i < a.size(); ++i) out.push_back(read_run(a[i]));
  return out;
}

// what: "condition 2" or "\"noise\"", for messages.
ConditionVelocities read_condition(const JsonField& field, const std::string& what,
                                   const std::string& fallback_label) {
  const JsonObject p = field.named(what).object().with_prefix(what + ": ");
  ConditionVelocities c;
  c.condition = p.get("condition").string();
  c.label = p.string_or("label", fallback_label);
  const JsonObject paper = p.get("paper").object().in(" in \"paper\"");
  c.paper_open_loop_cm_s = paper.get("open_loop_cm_s").number();
  c.paper_graph_cm_s = paper.get("graph_cm_s").number();
  if (const auto sd = paper.find("sd_cm_s")) c.paper_sd_cm_s = sd->number();
  c.open_loop = read_runs(p.get("open_loop"));
  c.graph = read_runs(p.get("graph"));
  if (const auto reflex = p.find("reflex")) c.reflex = read_runs(*reflex);
  return c;
}

VelocityResults read_results(const JsonInput& input) {
  const JsonObject root = json_root_object(input, "results");
  VelocityResults out;
  const JsonArray list = root.get("conditions").array("an array of conditions");
  for (std::size_t i = 0; i < list.size(); ++i) {
    out.conditions.push_back(read_condition(list[i], "condition " + std::to_string(i), ""));
  }
  if (const auto noise = root.find("noise")) {
    out.conditions.push_back(read_condition(*noise, "\"noise\"", "rough terrain + servo noise"));
  }
  return out;
}

}  // namespace

double VelocityRun::time_of(std::size_t i) const {
  const double n = static_cast<double>(velocity_cm_s.size());
  return duration_s - (n - 1.0 - static_cast<double>(i)) * sample_period_s;
}

VelocityResults velocity_results_from_json(const JsonDocument& document) {
  return read_results(JsonInput(document));
}

VelocityResults load_velocity_results(const std::string& path) {
  return velocity_results_from_json(JsonDocument::load_file(path));
}

VelocityResults velocity_results_from_json(const nlohmann::json& results,
                                           const std::string& file_label) {
  return read_results(JsonInput(results, file_label));
}

MeanSd mean_velocity_of(const std::vector<VelocityRun>& runs) {
  MeanSd s;
  for (const VelocityRun& r : runs) {
    if (!r.ok) continue;
    s.mean += r.mean_velocity_cm_s;
    ++s.n;
  }
  if (s.n == 0) return s;
  s.mean /= static_cast<double>(s.n);
  if (s.n < 2) return s;
  double ss = 0;
  for (const VelocityRun& r : runs)
    if (r.ok) ss += (r.mean_velocity_cm_s - s.mean) * (r.mean_velocity_cm_s - s.mean);
  s.sd = std::sqrt(ss / static_cast<double>(s.n - 1));
  return s;
}

}  // namespace sg
