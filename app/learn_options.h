// The options of online learning that `replay --learn` and `learn-study` share: the learning
// rule (--learn-rule) and the protection rule's cap (--online-cap), read and checked before
// anything runs (core/graph/online_learning.h).
#pragma once

#include <string>

#include "app/cli_args.h"
#include "core/graph/motion_graph.h"

namespace sg {

namespace learn_option {
OptionSpec rule();
OptionSpec cap();
}  // namespace learn_option

// --learn-rule count|progress (default count). Throws InputError for `command`.
LearnRule parse_learn_rule(const CliArgs& args, const std::string& command);
// --online-cap: a finite number >= 0, or "none" (no cap: infinity, the default).
double parse_online_cap(const CliArgs& args, const std::string& command);

}  // namespace sg
