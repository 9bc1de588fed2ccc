#include "core/experiment/job_spec.h"

#include <cctype>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/experiment/sweep_parameters.h"
#include "core/sim/condition.h"
#include "keyframes/io/input_error.h"
#include "keyframes/io/json_document.h"
#include "keyframes/io/json_fields.h"
#include "keyframes/io/number_text.h"

namespace sg {

const char* to_string(JobKind kind) {
  switch (kind) {
    case JobKind::Record:
      return "record";
    case JobKind::OpenLoop:
      return "open-loop";
    case JobKind::Replay:
      return "replay";
    case JobKind::Reflex:
      return "reflex";
  }
  return "?";
}

bool valid_job_id(std::string_view id) {
  if (id.empty()) return false;
  for (const char c : id)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_' &&
        c != '=')
      return false;
  return true;
}

nlohmann::json job_spec_json(const JobSpec& spec) {
  nlohmann::ordered_json j;
  j["format"] = kJobFileFormat;
  j["version"] = kJobFileVersion;
  j["id"] = spec.id;
  j["kind"] = to_string(spec.kind);
  j["robot"] = spec.robot;
  if (!spec.motion.empty()) j["motion"] = spec.motion;
  if (!spec.graph.empty()) j["graph"] = spec.graph;
  j["condition"] = spec.condition;
  j["seed"] = spec.seed;
  if (spec.kind != JobKind::Record) j["duration"] = spec.duration;
  j["parameters"] = nlohmann::ordered_json::object();
  for (const auto& [name, value] : spec.parameters) j["parameters"][name] = value;
  if (spec.transition_time) j["transition_time"] = *spec.transition_time;
  j["velocity_series"] = spec.velocity_series;
  if (!spec.trace.empty()) j["trace"] = spec.trace;
  return nlohmann::json::parse(j.dump());  // (the order is kept by job_spec_text)
}

std::string job_spec_text(const JobSpec& spec) {
  // The fields in a fixed order, one spec per file.
  nlohmann::ordered_json j;
  const nlohmann::json plain = job_spec_json(spec);
  for (const char* key :
       {"format", "version", "id", "kind", "robot", "motion", "graph", "condition", "seed",
        "duration", "parameters", "transition_time", "velocity_series", "trace"})
    if (plain.contains(key)) j[key] = plain[key];
  return j.dump(1) + "\n";
}

namespace {

JobKind kind_of(const JsonField& field) {
  const std::string s = field.string();
  for (const JobKind k : {JobKind::Record, JobKind::OpenLoop, JobKind::Replay, JobKind::Reflex})
    if (s == to_string(k)) return k;
  field.fail("\"kind\" must be \"record\", \"open-loop\", \"replay\" or \"reflex\", not " +
             json_quoted(s));
}

}  // namespace

namespace {

JobSpec job_spec_from_document(const JsonDocument& doc) {
  const JsonInput input(doc);
  const JsonObject root = json_root_object(input, "job");
  check_json_format(root, "job", kJobFileFormat, kJobFileVersion);
  root.allow_only({"format", "version", "id", "kind", "robot", "motion", "graph", "condition",
                   "seed", "duration", "parameters", "transition_time", "velocity_series",
                   "trace"});
  JobSpec spec;
  const JsonField id = root.get("id");
  spec.id = id.string();
  if (!valid_job_id(spec.id))
    id.fail("\"id\" must be a file name: letters, digits and . - _ = only, not " +
            json_quoted(spec.id));
  spec.kind = kind_of(root.get("kind"));
  spec.robot = root.get("robot").non_empty_string();
  const auto need = [&](std::string_view name) {
    return root.get(name).non_empty_string();  // "is missing" at the object's line
  };
  if (spec.kind != JobKind::Replay) spec.motion = need("motion");
  if (const auto m = root.find("motion"); m && spec.kind == JobKind::Replay)
    spec.motion = m->string();
  const bool needs_graph = spec.kind == JobKind::Record || spec.kind == JobKind::Replay;
  spec.graph = needs_graph ? need("graph") : root.string_or("graph", "");
  const JsonField condition = root.get("condition");
  spec.condition = condition.string();
  bool servo_noise = false;
  try {
    servo_noise = Condition::parse(spec.condition, "condition").servo_noise;
  } catch (const std::exception& e) {
    const auto* ie = dynamic_cast<const InputError*>(&e);
    condition.fail(ie ? ie->reason() : std::string(e.what()));
  }
  if (servo_noise && spec.kind == JobKind::Reflex)
    condition.fail(
        "the reflex baseline has no servo-noise version: a reflex job's condition "
        "cannot have 'noise'");
  spec.seed = root.get("seed").unsigned_integer();
  if (spec.kind != JobKind::Record)
    spec.duration = root.get("duration").number(NumberRange::positive());
  else if (root.has("duration"))
    root.get("duration").fail("a record job has no \"duration\" (its executions set its length)");
  const JsonObject parameters = root.get("parameters").object();
  for (const JsonField& p : parameters.members()) {
    const std::string name = p.pointer().back();
    const SweepParameter* known = find_sweep_parameter(name);
    if (!known) p.fail("unknown parameter " + json_quoted(name) + " (sensegraph sweep --list)");
    const double v = p.number(NumberRange::closed(known->min, known->max));
    if (known->whole && v != static_cast<double>(static_cast<long long>(v)))
      p.fail(p.name() + " must be a whole number, is " + shortest_text(v));
    spec.parameters[name] = v;
  }
  if (const auto t = root.find("transition_time"))
    spec.transition_time = t->number(NumberRange::positive());
  spec.velocity_series = root.boolean_or("velocity_series", true);
  spec.trace = root.string_or("trace", "");
  if (!spec.trace.empty() && spec.kind != JobKind::Replay)
    root.get("trace").fail("only a replay job has a \"trace\"");
  return spec;
}

}  // namespace

JobSpec job_spec_from_json(std::string_view text, const std::string& file_label) {
  return job_spec_from_document(JsonDocument::parse(text, file_label));
}

JobSpec load_job_spec(const std::string& path) {
  return job_spec_from_document(JsonDocument::load_file(path));
}

}  // namespace sg
