#pragma once
// A small command-line parser shared by all subcommands: positionals, `--name value`,
// `--name=value`, repeatable options and boolean flags. Unknown options are errors.
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace dismantle::app {

class Args {
 public:
  // valueOptions take a value (may repeat); flags take none.
  Args(const std::vector<std::string>& argv, std::set<std::string> valueOptions, std::set<std::string> flags);

  const std::vector<std::string>& positionals() const { return positionals_; }
  bool flag(const std::string& name) const { return flags_.count(name) > 0; }
  std::optional<std::string> value(const std::string& name) const;
  std::vector<std::string> values(const std::string& name) const;
  double number(const std::string& name, double fallback) const;  // throws UsageError if not a number
  int integer(const std::string& name, int fallback) const;
  // A distance >= 0 or "off" (+inf), e.g. --tolerance (SPEC §3.2).
  double tolerance(const std::string& name, double fallback) const;

 private:
  std::vector<std::string> positionals_;
  std::set<std::string> flags_;
  std::map<std::string, std::vector<std::string>> values_;
};

// Wrong usage of the command line: printed with the command's usage, exit code 2.
struct UsageError {
  std::string message;
};

}  // namespace dismantle::app
