#pragma once
// The removal-action editor shown in Properties for the focus partition (see action_editor.cpp).
#include <cstdint>
#include <vector>

#include "engine/session/plan_session.h"

namespace dismantle::ui {

class Workbench;

class ActionEditor {
 public:
  void draw(Workbench& wb, int partition);

 private:
  std::vector<PlanSession::ActionState> states_;
  int cachedPartition_ = -1;
  std::uint64_t cachedEdits_ = ~std::uint64_t{0};
  void extendedMotion(Workbench& wb, int partition);
  void designatedSlider(Workbench& wb, int partition, const PlanSession::ActionState& state);
  std::vector<Vec3> legs_;  // the extended motion being entered
  float leg_[3] = {0, 0, 1};
  int legsFor_ = -1;
  int sliderValue_ = 0;
  bool sliderActive_ = false;
};

}  // namespace dismantle::ui
