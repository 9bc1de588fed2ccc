// Minimal, strict command-line options for the subcommands: "--name value", "--name=value"
// and "--flag". Unknown options, missing values and malformed numbers are InputErrors, so a
// typo gets a one-line message and exit code 2 instead of a silently ignored option.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sg {

struct OptionSpec {
  std::string name;         // without the leading "--"
  bool takes_value = true;  // false: a flag
  std::string value_name;   // for help: "FILE", "S", ...
  std::string help;
  bool repeatable = false;
};

class CliArgs {
 public:
  // Throws InputError("sensegraph <command>", 0, reason) on a bad command line.
  CliArgs(const std::string& command, const std::vector<std::string>& argv,
          const std::vector<OptionSpec>& specs);

  bool has(const std::string& name) const;
  std::string get(const std::string& name, const std::string& fallback = "") const;
  std::vector<std::string> all(const std::string& name) const;
  std::string require(const std::string& name) const;
  double get_double(const std::string& name, double fallback) const;
  std::uint64_t get_uint(const std::string& name, std::uint64_t fallback) const;
  const std::vector<std::string>& positional() const { return positional_; }
  bool help_requested() const { return help_; }

 private:
  std::string command_;
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positional_;
  bool help_ = false;
};

std::string format_help(const std::string& usage, const std::string& summary,
                        const std::vector<OptionSpec>& specs);

}  // namespace sg
