#include "app/cli_args.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "keyframes/io/input_error.h"

namespace sg {

CliArgs::CliArgs(const std::string& command, const std::vector<std::string>& argv,
                 const std::vector<OptionSpec>& specs)
    : command_("sensegraph " + command) {
  auto find = [&](const std::string& name) -> const OptionSpec* {
    for (const OptionSpec& s : specs)
      if (s.name == name) return &s;
    return nullptr;
  };
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a == "--help" || a == "-h") {
      help_ = true;
      continue;
    }
    if (a.rfind("--", 0) != 0) {
      positional_.push_back(a);
      continue;
    }
    std::string name = a.substr(2), value;
    bool inline_value = false;
    if (const size_t eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
      inline_value = true;
    }
    const OptionSpec* spec = find(name);
    if (!spec) throw InputError(command_, 0, "unknown option '--" + name + "' (see --help)");
    if (spec->takes_value) {
      if (!inline_value) {
        if (i + 1 >= argv.size())
          throw InputError(command_, 0, "option '--" + name + "' needs a value");
        value = argv[++i];
      }
    } else if (inline_value) {
      throw InputError(command_, 0, "option '--" + name + "' takes no value");
    }
    auto& slot = values_[name];
    if (!slot.empty() && !spec->repeatable)
      throw InputError(command_, 0, "option '--" + name + "' given twice");
    slot.push_back(value);
  }
}

bool CliArgs::has(const std::string& name) const {
  return values_.count(name) > 0;
}

std::string CliArgs::get(const std::string& name, const std::string& fallback) const {
  auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second.back();
}

std::vector<std::string> CliArgs::all(const std::string& name) const {
  auto it = values_.find(name);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

std::string CliArgs::require(const std::string& name) const {
  if (!has(name)) throw InputError(command_, 0, "missing required option '--" + name + "'");
  return get(name);
}

double CliArgs::get_double(const std::string& name, double fallback) const {
  if (!has(name)) return fallback;
  const std::string s = get(name);
  double v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v))
    throw InputError(command_, 0, "option '--" + name + "' needs a number, got '" + s + "'");
  return v;
}

std::uint64_t CliArgs::get_uint(const std::string& name, std::uint64_t fallback) const {
  if (!has(name)) return fallback;
  const std::string s = get(name);
  std::uint64_t v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size())
    throw InputError(command_, 0,
                     "option '--" + name + "' needs a non-negative integer, got '" + s + "'");
  return v;
}

std::string format_help(const std::string& usage, const std::string& summary,
                        const std::vector<OptionSpec>& specs) {
  std::ostringstream out;
  out << "usage: " << usage << "\n\n" << summary << "\n\noptions:\n";
  for (const OptionSpec& s : specs) {
    std::string left = "  --" + s.name + (s.takes_value ? " " + s.value_name : "");
    if (left.size() < 24)
      left.resize(24, ' ');
    else
      left += "  ";
    out << left << s.help << "\n";
  }
  out << "  --help                show this help\n";
  return out.str();
}

}  // namespace sg
