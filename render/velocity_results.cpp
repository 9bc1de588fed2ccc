#include "render/velocity_results.h"

#include <cmath>

#include "keyframes/io/input_error.h"

namespace sg {

namespace {

using json = nlohmann::json;
using Pointer = json::json_pointer;

// Reads the fields the plots need and names the failing value on error.
class Reader {
 public:
  Reader(const json& root, std::string file, const JsonDocument* document)
      : root_(root), file_(std::move(file)), document_(document) {}

  [[noreturn]] void fail(const Pointer& at, const std::string& reason) const {
    if (document_) document_->fail(at, reason);
    throw InputError(file_, 0, at.to_string() + ": " + reason);
  }

  const json& at(const Pointer& p, json::value_t type, const char* what) const {
    if (!root_.contains(p))
      fail(p, "missing \"" + (p.empty() ? std::string() : p.back()) + "\" (" + what + ")");
    const json& v = root_.at(p);
    const bool number = type == json::value_t::number_float;
    if (number ? !v.is_number() : v.type() != type) fail(p, std::string("expected ") + what);
    return v;
  }
  double number(const Pointer& p) const {
    const double x = at(p, json::value_t::number_float, "a number").get<double>();
    if (!std::isfinite(x)) fail(p, "not a finite number");
    return x;
  }
  std::string text(const Pointer& p) const {
    return at(p, json::value_t::string, "a string").get<std::string>();
  }

  VelocityRun run(const Pointer& p) const {
    VelocityRun r;
    r.mode = text(p / "mode");
    const json& seed = at(p / "seed", json::value_t::number_float, "a seed number");
    if (!seed.is_number_integer() || seed.get<std::int64_t>() < 0)
      fail(p / "seed", "expected a non-negative integer");
    r.seed = seed.get<std::uint64_t>();
    r.ok = !root_.at(p).contains("ok") || at(p / "ok", json::value_t::boolean, "true or false");
    r.duration_s = number(p / "duration_s");
    r.mean_velocity_cm_s = number(p / "mean_velocity_cm_s");
    r.sample_period_s = number(p / "sample_period_s");
    if (!(r.sample_period_s > 0)) fail(p / "sample_period_s", "must be positive");
    const json& series = at(p / "velocity_cm_s", json::value_t::array, "an array of numbers");
    r.velocity_cm_s.reserve(series.size());
    for (std::size_t i = 0; i < series.size(); ++i)
      r.velocity_cm_s.push_back(number(p / "velocity_cm_s" / i));
    return r;
  }

  std::vector<VelocityRun> runs(const Pointer& p) const {
    const json& a = at(p, json::value_t::array, "an array of runs");
    std::vector<VelocityRun> out;
    for (std::size_t i = 0; i < a.size(); ++i) out.push_back(run(p / i));
    return out;
  }

  ConditionVelocities condition(const Pointer& p, const std::string& fallback_label) const {
    ConditionVelocities c;
    c.condition = text(p / "condition");
    c.label = root_.at(p).contains("label") ? text(p / "label") : fallback_label;
    c.paper_open_loop_cm_s = number(p / "paper" / "open_loop_cm_s");
    c.paper_graph_cm_s = number(p / "paper" / "graph_cm_s");
    if (root_.at(p / "paper").contains("sd_cm_s"))
      c.paper_sd_cm_s = number(p / "paper" / "sd_cm_s");
    c.open_loop = runs(p / "open_loop");
    c.graph = runs(p / "graph");
    return c;
  }

  VelocityResults results() const {
    if (!root_.is_object()) fail(Pointer(), "expected the object sensegraph paper writes");
    VelocityResults out;
    const Pointer list("/conditions");
    const json& a = at(list, json::value_t::array, "an array of conditions");
    for (std::size_t i = 0; i < a.size(); ++i) out.conditions.push_back(condition(list / i, ""));
    if (root_.contains("noise"))
      out.conditions.push_back(condition(Pointer("/noise"), "rough terrain + servo noise"));
    return out;
  }

 private:
  const json& root_;
  std::string file_;
  const JsonDocument* document_;
};

}  // namespace

double VelocityRun::time_of(std::size_t i) const {
  const double n = static_cast<double>(velocity_cm_s.size());
  return duration_s - (n - 1.0 - static_cast<double>(i)) * sample_period_s;
}

VelocityResults velocity_results_from_json(const JsonDocument& document) {
  return Reader(document.root(), document.file(), &document).results();
}

VelocityResults load_velocity_results(const std::string& path) {
  return velocity_results_from_json(JsonDocument::load_file(path));
}

VelocityResults velocity_results_from_json(const nlohmann::json& results,
                                           const std::string& file_label) {
  return Reader(results, file_label, nullptr).results();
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
