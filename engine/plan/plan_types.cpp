#include "engine/plan/plan_types.h"

#include <cmath>

namespace dismantle {
namespace {

std::int64_t quantize(double x) { return static_cast<std::int64_t>(std::llround(x * 1e9)); }

}  // namespace

ActionKey singularKey(const Vec3& d) {
  ActionKey k;
  k.type = ActionType::Singular;
  for (int i = 0; i < 3; ++i) k.q[i] = quantize(d[i]);
  return k;
}

ActionKey dualKey(const Vec3& p, const Vec3& s) {
  ActionKey k;
  k.type = ActionType::Dual;
  for (int i = 0; i < 3; ++i) {
    k.q[i] = quantize(p[i]);
    k.q[3 + i] = quantize(s[i]);
  }
  return k;
}

ActionKey extendedKey() {
  ActionKey k;
  k.type = ActionType::Extended;
  return k;
}

std::vector<Vec3> ChosenAction::path(double delta) const {
  switch (type) {
    case ActionType::Singular:
      return {sampleDir};
    case ActionType::Dual:
      if (stop <= 0) return {secondary};
      return {Vec3(primary * (stop * delta)), secondary};
    case ActionType::Extended:
      return legs;
  }
  return {};
}

std::size_t PlanResult::peeledCount() const {
  std::size_t n = 0;
  for (const auto& p : peeling) n += p.actors.size();
  return n;
}

}  // namespace dismantle
