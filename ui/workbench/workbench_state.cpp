// `dump-state` (script): what the workbench shows, as JSON, so tests can check panels,
// selection, flags, the plan and the focus without reading pixels.
#include <nlohmann/json.hpp>

#include "engine/plan/plan_text.h"
#include "ui/plan/action_text.h"
#include "ui/plan/focus.h"
#include "ui/workbench/workbench.h"

namespace dismantle::ui {

std::string Workbench::stateJson() const {
  nlohmann::json j;
  j["panels"] = drawnPanels_;
  j["document"] = doc_.path;
  j["parts"] = doc_.partCount();
  j["style"] = styleName(style_);
  j["ground"] = showGround_;
  j["busy"] = busy();
  j["frames"] = frameIndex_;  // drawn so far (frame pacing, frame_pacer.h)
  j["preprocess_seconds"] = lastPreprocessSeconds_;
  j["preprocessed"] = doc_.info != nullptr;
  auto names = [&](auto pred) {
    nlohmann::json a = nlohmann::json::array();
    for (int p = 0; p < doc_.partCount(); ++p)
      if (pred(p)) a.push_back(doc_.partName(p));
    return a;
  };
  j["required"] = names([&](int p) { return doc_.isRequired(p); });
  j["fixed"] = names([&](int p) { return doc_.isFixed(p); });
  j["selection"] = nlohmann::json::array();
  for (int p : selection_) j["selection"].push_back(doc_.partName(p));
  j["viewport"] = {viewportRect_.x, viewportRect_.y, viewportRect_.w, viewportRect_.h};
  j["modified"] = doc_.modified;
  j["status_hint"] = statusHint();
  j["params"] = {{"tolerance", doc_.params.tolerance}, {"sigma", doc_.params.sigma},   {"lambda", doc_.params.lambda},
                 {"fov", doc_.params.fovDeg},         {"res", doc_.params.res},       {"contact", doc_.params.contactD},
                 {"stops", doc_.params.stops},        {"backend", doc_.params.backend}};
  j["separators"] = names([&](int p) { return doc_.isSeparator(p); });
  j["look"] = nlohmann::json::parse(lookJson());
  j["workspace"] = doc_.workspacePath;
  j["up"] = camera_.zUp ? "z" : "y";
  j["projection"] = camera_.orthographic ? "orthographic" : "perspective";
  j["labels"] = nlohmann::json::array();  // as drawn in the last frame, pixels of the 3D view
  for (const ScreenLabel& l : labels_)  // where it is and what its leader points at
    j["labels"].push_back({{"text", l.text}, {"x", l.x}, {"y", l.y}, {"anchor", {l.anchorX, l.anchorY}}});
  j["section"] = section_.axis < 0 ? nlohmann::json(nullptr)
                                   : nlohmann::json{{"axis", std::string(1, char('x' + section_.axis))},
                                                    {"position", section_.position},
                                                    {"flip", section_.flip}};
  j["explosion"] = explosion_;
  // As set (remembered); "drawn" is what the view uses now (only the explosion preview blurs).
  j["blur"] = {{"frames", settings_.explosionBlur.frames},
               {"persistence", settings_.explosionBlur.persistence},
               {"drawn_frames", scene_->motionBlur().frames}};
  // Where the required parts are on screen (window pixels), so tests can look for their red.
  if (doc_.hasModel() && viewportRect_.w > 0) {
    std::optional<Eigen::Vector4f> box;  // x0, y0, x1, y1 around each required part's projected box
    for (int p = 0; p < doc_.partCount(); ++p) {
      if (!doc_.isRequired(p)) continue;
      const auto s = camera_.screenBox(doc_.assembly->partBox(p), viewportRect_.w, viewportRect_.h);
      if (!s) continue;
      if (!box) box = *s;
      box->head<2>() = box->head<2>().cwiseMin(s->head<2>());
      box->tail<2>() = box->tail<2>().cwiseMax(s->tail<2>());
    }
    if (box)
      j["required_screen_box"] = {viewportRect_.x + box->x(), viewportRect_.y + box->y(), viewportRect_.x + box->z(),
                                  viewportRect_.y + box->w()};
  }
  if (doc_.plan) {
    PlanSession& s = *doc_.plan;
    const PlanResult& plan = s.plan();
    nlohmann::json pj;
    pj["solved"] = plan.solved;
    pj["phases"] = plan.phases.size();
    pj["steps"] = plan.sequence.size();
    pj["problems"] = nlohmann::json::array();
    // In the Plan panel's order, each with the sentence it leads with (issue 17).
    for (const Problem& pr : plan.problems)
      pj["problems"].push_back({{"partition", s.label(pr.partition)},
                                {"reason", pr.reason},
                                {"sentence", problemSentence(pr, s.planner().tree(), s.assembly())}});
    pj["inseparable"] = nlohmann::json::array();
    for (const InseparableSet& set : plan.inseparable)
      pj["inseparable"].push_back(inseparableSentence(set, s.planner().tree(), s.assembly()));
    pj["suggestions"] = nlohmann::json::array();  // in the Plan panel's order (issue 12)
    for (const FusionSuggestion& sg : plan.suggestions)
      pj["suggestions"].push_back(suggestionSentence(sg, s.planner().tree(), s.assembly()));
    pj["sequence"] = nlohmann::json::array();
    for (const SequenceStep& st : plan.sequence) pj["sequence"].push_back(s.label(st.partition));
    nlohmann::json fused = nlohmann::json::array(), designated = nlohmann::json::array();
    for (const PartitionNode& n : s.planner().tree().nodes()) {
      if (!n.alive) continue;
      if (n.id > doc_.partCount()) fused.push_back(s.partNames(n.id, 1000));
      if (n.designated)
        designated.push_back({{"partition", s.label(n.id)}, {"action", actionKeyText(n.designated->key)}});
    }
    pj["fused"] = fused;
    pj["designated"] = designated;
    pj["can_undo"] = canUndo();
    pj["focus_sequence"] = nlohmann::json::array();  // the steps inside the focus (Plan panel)
    for (const SequenceStep& st : plan.sequence)
      if (insideFocus(s.planner().tree(), focus_, st.partition)) pj["focus_sequence"].push_back(s.label(st.partition));
    j["plan"] = pj;
  }
  // The focus partition (§4.2.2): its path, its children (the working set) and how each part is
  // drawn — shown (working set), ghost (dimmed context) or hidden — as last given to the renderer.
  j["focus"] = doc_.plan ? doc_.plan->label(focus_) : "P0";
  j["focus_path"] = nlohmann::json::array();
  j["working_set"] = nlohmann::json::array();
  if (doc_.plan) {
    for (int x : focusPath()) j["focus_path"].push_back(doc_.plan->label(x));
    for (int c : doc_.plan->planner().tree().node(focus_).children) j["working_set"].push_back(doc_.plan->label(c));
  }
  j["shown_parts"] =
      names([&](int p) { return p < int(appearance_.size()) && appearance_[p].visible && appearance_[p].pickable; });
  j["ghost_parts"] =
      names([&](int p) { return p < int(appearance_.size()) && appearance_[p].visible && !appearance_[p].pickable; });
  j["hidden_parts"] = names([&](int p) { return p < int(appearance_.size()) && !appearance_[p].visible; });
  // The diagnosis, or the suggestion the Plan panel previews (Workbench::previewSuggestion).
  j["outlined_parts"] = names([&](int p) { return p < int(appearance_.size()) && appearance_[p].problem; });
  j["selected_partitions"] = nlohmann::json::array();
  for (int x : selectedPartitions_)
    j["selected_partitions"].push_back(doc_.plan ? doc_.plan->label(x) : std::to_string(x));
  animationState(j);
  j["frame"] = frameIndex_;
  return j.dump(2);
}
}  // namespace dismantle::ui
