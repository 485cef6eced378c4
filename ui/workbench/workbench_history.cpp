// One undo timeline for the document (issue 14): every command that changes a fact of the
// document — a planner edit, a preprocessing parameter, a fixed part, the view's look — records
// the facts before and after it (EditHistory), marks the document modified and replans. Undo
// restores the facts before; the planner gets its problem state back as a whole (a value,
// ProblemState), so the imported partitions it dissolved for an edit come back with it.
#include <nlohmann/json.hpp>

#include "ui/workbench/workbench.h"

namespace dismantle::ui {

DocumentFacts Workbench::facts() const {
  DocumentFacts f;
  if (doc_.plan) f.problem = doc_.plan->planner().state();
  f.params = doc_.params;
  f.required = doc_.required;
  f.look = lookJson();
  return f;
}

void Workbench::recordEdit(const std::string& what, DocumentFacts before, bool coalesce) {
  history_.record(what, std::move(before), facts(), coalesce);
}

void Workbench::restoreFacts(const DocumentFacts& f) {
  doc_.params = f.params;
  doc_.required = f.required;
  applyLookJson(f.look);
  if (doc_.plan && f.problem) {
    try {
      doc_.plan->planner().setState(*f.problem);
    } catch (const std::exception& e) {  // made for static information this planner lacks
      log(LogEntry::Level::Warning, std::string("undo: the earlier problem does not fit the new static information: ") + e.what());
    }
  }
  if (doc_.plan)
    afterPlanEdit();
  else
    sceneDirty_ = true, ++planEdits_;
  doc_.modified = !history_.atSaved();  // undone back to where it was opened or saved: unmodified
}

void Workbench::undo() { stepHistory(false); }

void Workbench::redo() { stepHistory(true); }

void Workbench::stepHistory(bool forward) {
  const std::string verb = forward ? "redo" : "undo";
  const EditHistory::Entry* e = forward ? history_.redo() : history_.undo();
  if (!e) {
    log(LogEntry::Level::Warning, verb + ": nothing to " + verb);
    return;
  }
  restoreFacts(forward ? e->after : e->before);
  log(LogEntry::Level::Info, (forward ? "redone: " : "undone: ") + e->what);
}

void Workbench::setPreprocessParams(const PreprocessParams& params, const std::string& what) {
  DocumentFacts before = facts();
  doc_.params = params;
  doc_.modified = true;
  // Consecutive changes of one parameter (a slider dragged) are one edit.
  recordEdit(what, std::move(before), true);
}

void Workbench::setBackground(const Eigen::Vector3f& top, const Eigen::Vector3f& bottom) {
  if (scene_->look().backgroundTop == top && scene_->look().backgroundBottom == bottom) return;
  DocumentFacts before = facts();
  scene_->look().backgroundTop = top;
  scene_->look().backgroundBottom = bottom;
  doc_.modified = true;
  recordEdit("background", std::move(before), true);
}

std::string Workbench::lookJson() const {
  const ViewLook& look = scene_->look();
  const auto rgb = [](const Eigen::Vector3f& c) { return nlohmann::json{c.x(), c.y(), c.z()}; };
  return nlohmann::json{{"background_top", rgb(look.backgroundTop)}, {"background_bottom", rgb(look.backgroundBottom)}}
      .dump();
}

void Workbench::applyLookJson(const std::string& text) {
  const auto j = nlohmann::json::parse(text, nullptr, false);
  if (!j.is_object()) return;  // a look is a convenience: a bad one is ignored, never fatal
  const auto rgb = [&](const char* key, Eigen::Vector3f& out) {
    if (!j.contains(key) || !j[key].is_array() || j[key].size() != 3) return;
    for (int i = 0; i < 3; ++i)
      if (j[key][std::size_t(i)].is_number()) out[i] = j[key][std::size_t(i)].get<float>();
  };
  ViewLook& look = scene_->look();
  rgb("background_top", look.backgroundTop);
  rgb("background_bottom", look.backgroundBottom);
}

}  // namespace dismantle::ui
