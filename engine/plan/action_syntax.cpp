#include "engine/plan/action_syntax.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "engine/core/error.h"

namespace dismantle {
namespace {

[[noreturn]] void bad(const std::string& text, const std::string& why) {
  throw Error("bad removal action '" + text + "': " + why +
              " (expected S(+z), S(0,0,1)#k, D(+x,+z)@k or E(x,y,z,...))");
}

std::optional<Vec3> axisToken(const std::string& t) {
  if (t.size() != 2 || (t[0] != '+' && t[0] != '-')) return std::nullopt;
  const double s = t[0] == '+' ? 1.0 : -1.0;
  switch (std::tolower(static_cast<unsigned char>(t[1]))) {
    case 'x': return Vec3(s, 0, 0);
    case 'y': return Vec3(0, s, 0);
    case 'z': return Vec3(0, 0, s);
    default: return std::nullopt;
  }
}

int parseIndex(const std::string& text, const std::string& s) {
  if (s.empty()) bad(text, "missing number after # or @");
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) bad(text, "'" + s + "' is not a whole number");
  return std::stoi(s);
}

}  // namespace

ActionText parseActionText(const std::string& text) {
  std::string t;
  for (char c : text)
    if (!std::isspace(static_cast<unsigned char>(c))) t += c;
  if (t.size() < 3) bad(text, "too short");
  ActionText a;
  const char kind = static_cast<char>(std::toupper(static_cast<unsigned char>(t[0])));
  if (kind == 'S') a.type = ActionType::Singular;
  else if (kind == 'D') a.type = ActionType::Dual;
  else if (kind == 'E') a.type = ActionType::Extended;
  else bad(text, "must start with S, D or E");
  if (t[1] != '(') bad(text, "missing '('");
  const auto close = t.find(')');
  if (close == std::string::npos) bad(text, "missing ')'");
  const std::string body = t.substr(2, close - 2), tail = t.substr(close + 1);
  std::vector<double> nums;
  std::stringstream ss(body);
  for (std::string tok; std::getline(ss, tok, ',');) {
    if (auto ax = axisToken(tok)) {
      nums.insert(nums.end(), {ax->x(), ax->y(), ax->z()});
      continue;
    }
    char* end = nullptr;
    const double v = std::strtod(tok.c_str(), &end);
    if (tok.empty() || end != tok.c_str() + tok.size() || !std::isfinite(v)) bad(text, "'" + tok + "' is neither a number nor an axis");
    nums.push_back(v);
  }
  if (nums.empty() || nums.size() % 3 != 0) bad(text, "directions need three numbers each");
  for (std::size_t k = 0; k < nums.size(); k += 3) a.vectors.emplace_back(nums[k], nums[k + 1], nums[k + 2]);
  for (const Vec3& v : a.vectors)
    if (v.squaredNorm() == 0) bad(text, "a direction is zero");
  if (a.type == ActionType::Singular && a.vectors.size() != 1) bad(text, "a singular action has one direction");
  if (a.type == ActionType::Dual && a.vectors.size() != 2) bad(text, "a dual action has two directions");
  if (!tail.empty()) {
    if (tail[0] == '#' && a.type == ActionType::Singular) a.sample = parseIndex(text, tail.substr(1));
    else if (tail[0] == '@' && a.type == ActionType::Dual) a.stop = parseIndex(text, tail.substr(1));
    else bad(text, "'" + tail + "' after ')': use #sample for S, @stop for D");
  }
  return a;
}

std::string formatAction(const ChosenAction& a) {
  auto v = [](const Vec3& d) {
    std::ostringstream o;
    o << d.x() << "," << d.y() << "," << d.z();
    return o.str();
  };
  switch (a.type) {
    case ActionType::Singular: return "S(" + v(a.dir) + ")#" + std::to_string(a.sample);
    case ActionType::Dual: return "D(" + v(a.primary) + "," + v(a.secondary) + ")@" + std::to_string(a.stop);
    case ActionType::Extended: {
      std::string s = "E(";
      for (std::size_t k = 0; k < a.legs.size(); ++k) s += (k ? "," : "") + v(a.legs[k]);
      return s + ")";
    }
  }
  return {};
}

Vec3 keyDirection(const ActionKey& key, int which) {
  return Vec3(double(key.q[3 * which]), double(key.q[3 * which + 1]), double(key.q[3 * which + 2])) * 1e-9;
}

std::string directionText(const Vec3& d) {
  static const char* axes[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i)
    if (std::abs(std::abs(d[i]) - 1.0) < 1e-6 && std::abs(d[(i + 1) % 3]) < 1e-6 && std::abs(d[(i + 2) % 3]) < 1e-6)
      return std::string(d[i] > 0 ? "+" : "-") + axes[i];
  char s[64];
  std::snprintf(s, sizeof s, "%.3f,%.3f,%.3f", d.x(), d.y(), d.z());
  return s;
}

std::string actionKeyText(const ActionKey& key) {
  switch (key.type) {
    case ActionType::Singular:
      return "S(" + directionText(keyDirection(key, 0)) + ")";
    case ActionType::Dual:
      return "D(" + directionText(keyDirection(key, 0)) + ", " + directionText(keyDirection(key, 1)) + ")";
    case ActionType::Extended:
      return "E(...)";
  }
  return "?";
}

}  // namespace dismantle
