#include "ui/plan/action_text.h"

#include <cmath>
#include <cstdio>

namespace dismantle::ui {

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

std::string chosenActionText(const ChosenAction& a) {
  switch (a.type) {
    case ActionType::Singular:
      return "S(" + directionText(a.dir) + ")  sample " + std::to_string(a.sample);
    case ActionType::Dual:
      return "D(" + directionText(a.primary) + ", " + directionText(a.secondary) + ")  stop " + std::to_string(a.stop);
    case ActionType::Extended:
      return "E(" + std::to_string(a.legs.size()) + " legs)";
  }
  return "?";
}

}  // namespace dismantle::ui
