#pragma once
// Text form of removal actions, for the command line and scripts:
//   S(+z)  S(0,0,1)  S(+z)#12        singular, optionally with sample k = j·res + i
//   D(+x,+z)  D(1,0,0,0,0,1)@7       dual (primary, secondary), optionally with the stop
//   E(0,0,5,1,0,0)                   extended: legs (0,0,5) then (1,0,0) on to infinity
// An axis token (+x −x +y −y +z −z, "-" for −) stands for three numbers.
#include <optional>
#include <string>
#include <vector>

#include "engine/plan/plan_types.h"

namespace dismantle {

struct ActionText {
  ActionType type = ActionType::Singular;
  std::vector<Vec3> vectors;  // singular: 1, dual: 2, extended: legs
  std::optional<int> sample, stop;
};

// Throws Error with a message naming the problem when the text is not an action.
ActionText parseActionText(const std::string& text);
std::string formatAction(const ChosenAction& a);

// How actions read in sentences and the workbench: axis directions by name ("S(+z)",
// "D(+z, -y)"), any other direction as three numbers.
// The direction stored in an action key (which = 0: singular d or dual primary, 1: dual secondary).
Vec3 keyDirection(const ActionKey& key, int which);
std::string directionText(const Vec3& d);
std::string actionKeyText(const ActionKey& key);

}  // namespace dismantle
