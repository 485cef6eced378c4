#include "ui/plan/action_text.h"

namespace dismantle::ui {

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
