#include "app/args.h"

#include <cmath>
#include <cstdlib>
#include <limits>

namespace dismantle::app {

Args::Args(const std::vector<std::string>& argv, std::set<std::string> valueOptions, std::set<std::string> flags) {
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.size() < 3 || a.rfind("--", 0) != 0) {
      positionals_.push_back(a);
      continue;
    }
    std::string name = a.substr(2), val;
    bool hasValue = false;
    if (auto eq = name.find('='); eq != std::string::npos) {
      val = name.substr(eq + 1);
      name = name.substr(0, eq);
      hasValue = true;
    }
    if (flags.count(name)) {
      if (hasValue) throw UsageError{"--" + name + " takes no value"};
      flags_.insert(name);
    } else if (valueOptions.count(name)) {
      if (!hasValue) {
        if (i + 1 >= argv.size()) throw UsageError{"--" + name + " needs a value"};
        val = argv[++i];
      }
      values_[name].push_back(val);
    } else {
      throw UsageError{"unknown option --" + name};
    }
  }
}

std::optional<std::string> Args::value(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end() || it->second.empty()) return std::nullopt;
  return it->second.back();
}

std::vector<std::string> Args::values(const std::string& name) const {
  auto it = values_.find(name);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

double Args::number(const std::string& name, double fallback) const {
  auto v = value(name);
  if (!v) return fallback;
  char* end = nullptr;
  double d = std::strtod(v->c_str(), &end);
  if (end == v->c_str() || *end != '\0') throw UsageError{"--" + name + " expects a number, got '" + *v + "'"};
  return d;
}

double Args::tolerance(const std::string& name, double fallback) const {
  const auto v = value(name);
  if (!v) return fallback;
  if (*v == "off") return std::numeric_limits<double>::infinity();
  const double d = number(name, fallback);
  if (!std::isfinite(d) || d < 0) throw UsageError{"--" + name + " expects a distance >= 0 in model units or 'off', got '" + *v + "'"};
  return d;
}

int Args::integer(const std::string& name, int fallback) const {
  auto v = value(name);
  if (!v) return fallback;
  char* end = nullptr;
  long d = std::strtol(v->c_str(), &end, 10);
  if (end == v->c_str() || *end != '\0' || d < -2147483647L || d > 2147483647L)
    throw UsageError{"--" + name + " expects an integer, got '" + *v + "'"};
  return static_cast<int>(d);
}

}  // namespace dismantle::app
