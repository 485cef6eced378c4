// Selection and the per-part flags a user sets before or while planning (SPEC §1.3): required,
// fixed, separator. With a planner they are planner edits (undoable, replanned at once);
// before preprocessing they are kept in the document.
#include <algorithm>

#include "engine/core/error.h"
#include "ui/workbench/workbench.h"

namespace dismantle::ui {

void Workbench::selectPart(int part, bool additive) {
  if (!additive) selection_.clear();
  if (part < 0 || part >= doc_.partCount()) {
    sceneDirty_ = true;
    return;
  }
  auto it = std::find(selection_.begin(), selection_.end(), part);
  if (it != selection_.end()) {
    if (additive) selection_.erase(it);  // Ctrl+click on a selected part deselects it
  } else {
    selection_.push_back(part);
  }
  syncPartitionSelection();
  sceneDirty_ = true;
}

void Workbench::selectByName(const std::vector<std::string>& names, bool additive) {
  if (!additive) selection_.clear();
  for (const std::string& n : names) {
    if (!doc_.hasModel()) throw Error("select " + n + ": no model is open");
    const auto p = doc_.assembly->findPart(n);
    if (!p) throw Error("select: no part named '" + n + "' in " + doc_.path);
    if (std::find(selection_.begin(), selection_.end(), *p) == selection_.end()) selection_.push_back(*p);
  }
  syncPartitionSelection();
  sceneDirty_ = true;
}

void Workbench::clearSelection() {
  selection_.clear();
  selectedPartitions_.clear();
  sceneDirty_ = true;
}

void Workbench::setRequired(const std::vector<int>& parts, bool required) {
  if (doc_.plan) {
    // A required part makes its leaf partition required; clearing it clears every partition
    // holding it, so it is no longer red anywhere.
    planEdit(required ? "required" : "not required", [&](Planner& planner) {
      for (int p : parts) {
        if (p < 0 || p >= doc_.partCount()) continue;
        int x = planner.tree().leafOf(p);
        if (required) {
          if (!planner.tree().node(x).required) planner.setRequired(x, true);
          continue;
        }
        for (; x > PartitionTree::kRoot; x = planner.tree().node(x).parent)
          if (planner.tree().node(x).required) planner.setRequired(x, false);
      }
    });
    return;
  }
  DocumentFacts before = facts();
  for (int p : parts)
    if (p >= 0 && p < doc_.partCount()) doc_.required[std::size_t(p)] = required;
  doc_.modified = true;
  sceneDirty_ = true;
  recordEdit(required ? "required" : "not required", std::move(before));
}

namespace {
void setName(std::vector<std::string>& names, const std::string& name, bool on) {
  auto it = std::find(names.begin(), names.end(), name);
  if (on && it == names.end()) names.push_back(name);
  if (!on && it != names.end()) names.erase(it);
}
}  // namespace

void Workbench::setFixed(const std::vector<int>& parts, bool fixed) {
  DocumentFacts before = facts();
  for (int p : parts) {
    if (p < 0 || p >= doc_.partCount()) continue;
    setName(doc_.params.fixed, doc_.partName(p), fixed);
    if (!fixed) setName(doc_.params.separators, doc_.partName(p), false);  // a separator is fixed
  }
  doc_.modified = true;
  sceneDirty_ = true;
  // In the planner at once (the parameters take effect at the next preprocessing run); the
  // parameters and the planner change as one edit.
  if (!doc_.plan) return recordEdit(fixed ? "fixed" : "not fixed", std::move(before));
  const PreprocessParams previous = before.params;
  if (!planEditFrom(std::move(before), fixed ? "fixed" : "not fixed", [&](Planner& planner) {
        for (int p : parts)
          if (p >= 0 && p < doc_.partCount() && !doc_.info->fixed[std::size_t(p)]) planner.setPlannerFixed(p, fixed);
      }))
    doc_.params = previous;  // refused: the marks stay as they were
}

void Workbench::setSeparator(const std::vector<int>& parts, bool separator) {
  DocumentFacts before = facts();
  for (int p : parts)
    if (p >= 0 && p < doc_.partCount()) setName(doc_.params.separators, doc_.partName(p), separator);
  doc_.modified = true;
  sceneDirty_ = true;
  const std::string what = separator ? "separator" : "not a separator";
  if (!doc_.plan || !separator) return recordEdit(what, std::move(before));
  // A separator is a fixed part for planning now; its occlusion culling needs preprocessing.
  const PreprocessParams previous = before.params;
  if (!planEditFrom(std::move(before), what, [&](Planner& planner) {
        for (int p : parts)
          if (p >= 0 && p < doc_.partCount() && !doc_.info->fixed[std::size_t(p)]) planner.setPlannerFixed(p, true);
      })) {
    doc_.params = previous;
    return;
  }
  log(LogEntry::Level::Info, "separators take full effect when preprocessing runs again");
}
}  // namespace dismantle::ui
