// The removal-action editor (§3.4.1.2, §4.2.2; SPEC §4.8): every evaluated action of the focus
// partition with its free / blocked state in the assembly as it stands and its blockers;
// designate or clear, the stop of a designated dual action (with its free stops in a strip under
// the slider) and the sample of a singular one.
// Evaluating every action costs one peeling state each, so the list is cached until an edit.
#include "ui/panels/action_editor.h"

#include <imgui.h>

#include <algorithm>
#include <utility>

#include "ui/panels/stop_strip.h"
#include "ui/plan/action_text.h"
#include "ui/plan/stop_runs.h"
#include "ui/workbench/workbench.h"

namespace dismantle::ui {
namespace {

const ImVec4 kFree(0.45f, 0.85f, 0.5f, 1), kBlocked(1, 0.45f, 0.4f, 1);

std::string blockerNames(PlanSession& s, const std::vector<int>& blockers) {
  std::string names;
  for (int b : blockers) names += (names.empty() ? "" : ", ") + s.label(b);
  return names.empty() ? "-" : names;
}

}  // namespace

// Extended motion entry (§3.4.1.3): legs typed as vectors, the last one goes on to infinity.
void ActionEditor::extendedMotion(Workbench& wb, int x) {
  const PartitionNode& node = wb.planSession()->planner().tree().node(x);
  if (legsFor_ != x) legs_ = node.extendedLegs.value_or(std::vector<Vec3>{}), legsFor_ = x;
  if (node.extendedLegs) {
    ImGui::Text("Extended motion: %zu legs, %zu blocking parts", node.extendedLegs->size(),
                node.extendedBlockers.size());
    ImGui::SameLine();
    if (ImGui::SmallButton("Clear##ext")) wb.clearExtendedMotion(x), legs_.clear();
  }
  if (!ImGui::TreeNode("Extended motion entry")) return;
  for (std::size_t i = 0; i < legs_.size(); ++i)
    ImGui::TextDisabled("leg %zu: (%.4g, %.4g, %.4g)%s", i + 1, legs_[i].x(), legs_[i].y(), legs_[i].z(),
                        i + 1 == legs_.size() ? " then on" : "");
  ImGui::SetNextItemWidth(-110);
  ImGui::InputFloat3("##leg", leg_);
  ImGui::SameLine();
  const Vec3 v(leg_[0], leg_[1], leg_[2]);
  ImGui::BeginDisabled(!(v.squaredNorm() > 0) || !v.allFinite());
  if (ImGui::Button("Add leg")) legs_.push_back(v);
  ImGui::EndDisabled();
  ImGui::BeginDisabled(legs_.empty() || wb.sweeping());
  if (ImGui::Button("Apply")) wb.setExtendedMotion(x, legs_);
  ImGui::SameLine();
  if (ImGui::Button("Remove last")) legs_.pop_back();
  ImGui::EndDisabled();
  if (wb.sweeping()) ImGui::TextDisabled("sweeping...");
  ImGui::TreePop();
}

// The stop of the designated dual action (its first arrow's length) with the free stops of its
// chain in a strip under it, or the sample of a singular one; full width above the table so 255
// stops get more than a pixel each. Applied when the slider is released: one drag, one undo step.
void ActionEditor::designatedSlider(Workbench& wb, int x, const PlanSession::ActionState& st) {
  const Designation& des = *wb.planSession()->planner().tree().node(x).designated;
  const PreprocessParams& p = wb.planSession()->planner().info().params;
  const bool dual = st.key.type == ActionType::Dual;
  if (!sliderActive_) sliderValue_ = dual ? des.stop.value_or(st.free ? st.free->stop : 0) : des.sample.value_or(-1);
  ImGui::SetNextItemWidth(-1);
  if (dual)
    ImGui::SliderInt("##stop", &sliderValue_, 0, p.stops - 1, "stop %d");
  else
    ImGui::SliderInt("##sample", &sliderValue_, -1, p.res * p.res - 1, sliderValue_ < 0 ? "any sample" : "sample %d");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(dual ? "Stop: how far the first move goes before the part turns (stop k = k * L / n)."
                           : "Sample: one of the slightly tilted directions around the axis that are tested\n"
                             "(a res x res grid within the angle alpha); any sample lets the planner choose.");
  sliderActive_ = ImGui::IsItemActive();
  const bool released = ImGui::IsItemDeactivatedAfterEdit();
  if (dual) drawStopStrip(st.stops, sliderValue_);  // which stops of the chain are free
  if (!released) return;
  Designation d{st.key, std::nullopt, std::nullopt};
  if (dual)
    d.stop = sliderValue_;
  else if (sliderValue_ >= 0)
    d.sample = sliderValue_;
  wb.designate(x, d);
}

void ActionEditor::draw(Workbench& wb, int x) {
  PlanSession& s = *wb.planSession();
  const Planner& planner = s.planner();
  const PartitionNode& node = planner.tree().node(x);
  if (x != cachedPartition_ || wb.planEdits() != cachedEdits_) {
    states_ = s.actionStates(x);
    // The designated action first (its slider with it), then the free ones, then the blocked.
    std::stable_sort(states_.begin(), states_.end(), [](const auto& a, const auto& b) {
      return std::make_pair(!a.designated, !a.free.has_value()) < std::make_pair(!b.designated, !b.free.has_value());
    });
    cachedPartition_ = x;
    cachedEdits_ = wb.planEdits();
  }
  if (const SequenceStep* step = s.stepOf(x))
    ImGui::Text("Removed in phase %d with %s", step->phase, chosenActionText(step->action).c_str());
  else
    ImGui::TextDisabled("Not part of the current plan.");
  if (node.designated) {
    ImGui::Text("Designated: %s", actionKeyText(node.designated->key).c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("Clear")) wb.clearDesignation(x);
  }
  extendedMotion(wb, x);
  if (states_.empty()) {
    ImGui::TextDisabled("No evaluated removal action (a fixed part, or parts that share none).");
    return;
  }
  if (node.designated)
    for (const auto& st : states_)
      if (st.designated) designatedSlider(wb, x, st);
  int freeCount = 0;
  for (const auto& st : states_) freeCount += st.free.has_value();
  ImGui::TextDisabled("%zu actions, %d free with every sibling in place", states_.size(), freeCount);
  if (!ImGui::BeginTable("actions", 4,
                         ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_ScrollY,
                         ImVec2(0, std::min(320.0f, 26.0f * float(states_.size() + 1)))))
    return;
  // The button before the blockers (issue 21: at the end it cut the names off in a narrow panel);
  // the names take the rest of the row, in full in their tooltip.
  ImGui::TableSetupColumn("action", ImGuiTableColumnFlags_WidthFixed, 104);
  ImGui::TableSetupColumn("state", ImGuiTableColumnFlags_WidthFixed, 52);  // with every sibling in place
  ImGui::TableSetupColumn("", ImGuiTableColumnFlags_WidthFixed, 40);
  ImGui::TableSetupColumn("blockers");
  ImGui::TableSetupScrollFreeze(0, 1);
  ImGui::TableHeadersRow();
  for (std::size_t i = 0; i < states_.size(); ++i) {
    const PlanSession::ActionState& st = states_[i];
    ImGui::PushID(int(i));
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    if (st.designated)
      ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "%s *", actionKeyText(st.key).c_str());
    else
      ImGui::TextUnformatted(actionKeyText(st.key).c_str());
    ImGui::TableNextColumn();
    ImGui::TextColored(st.free ? kFree : kBlocked, st.free ? "free" : "blocked");
    if (!st.stops.empty() && ImGui::IsItemHovered())
      ImGui::SetTooltip("free stops: %s", freeStopsText(st.stops).c_str());
    ImGui::TableNextColumn();
    if (!st.designated) {
      if (ImGui::SmallButton("Use")) wb.designate(x, Designation{st.key, std::nullopt, std::nullopt});
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("Designate %s: the plan removes the partition with it", actionKeyText(st.key).c_str());
    } else if (ImGui::SmallButton("Clear")) {
      wb.clearDesignation(x);
    }
    ImGui::TableNextColumn();
    // A free action is free at some sample or stop; its blockers hold only the others: say so
    // rather than list them as if they blocked it.
    const std::string names = st.blockers.empty() ? std::string()
                              : st.free ? (st.key.type == ActionType::Dual ? "other stops: " : "other samples: ") +
                                              blockerNames(s, st.blockers)
                                        : blockerNames(s, st.blockers);
    if (st.free) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::Selectable(names.c_str(), false);
    if (st.free) ImGui::PopStyleColor();
    if (ImGui::IsItemHovered() && !st.blockers.empty())
      ImGui::SetTooltip("%s\nRight-click to say a part does not really block this motion (erase the\n"
                        "blocking relation, thesis §3.4.3)", names.c_str());
    if (!st.blockers.empty() && ImGui::BeginPopupContextItem("erase")) {
      ImGui::TextDisabled("%s of %s is not blocked by ...", actionKeyText(st.key).c_str(), s.label(x).c_str());
      for (int b : st.blockers)
        if (ImGui::MenuItem(s.label(b).c_str())) wb.eraseRelation(x, st.key, b);
      ImGui::EndPopup();
    }
    ImGui::PopID();
  }
  ImGui::EndTable();
}

}  // namespace dismantle::ui
