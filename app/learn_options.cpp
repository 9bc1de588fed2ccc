#include "app/learn_options.h"

#include <cmath>
#include <limits>

#include "core/graph/online_learning.h"
#include "keyframes/io/input_error.h"

namespace sg {

OptionSpec learn_option::rule() {
  return {"learn-rule", true, "RULE",
          "what a learning replay keeps: count (every transition met, default) or progress "
          "(only those with forward progress over the motion period around them; "
          "docs/interpretation.md)"};
}

OptionSpec learn_option::cap() {
  return {"online-cap", true, "CAP",
          "the protection rule's online share cap: a number >= 0, or none (no cap, the default; "
          "docs/interpretation.md)"};
}

LearnRule parse_learn_rule(const CliArgs& args, const std::string& command) {
  if (!args.has("learn-rule")) return LearnRule::Count;
  const std::string name = args.get("learn-rule");
  if (const auto rule = learn_rule_from_name(name)) return *rule;
  throw InputError(command, 0, "--learn-rule must be count or progress, got '" + name + "'");
}

double parse_online_cap(const CliArgs& args, const std::string& command) {
  if (!args.has("online-cap")) return kDefaultOnlineShareCap;
  if (args.get("online-cap") == "none") return std::numeric_limits<double>::infinity();
  const double cap = args.get_double("online-cap", 0.0);
  if (!(cap >= 0.0)) throw InputError(command, 0, "--online-cap must be a number >= 0 or none");
  return cap;
}

}  // namespace sg
