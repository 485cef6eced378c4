#pragma once
// One undo timeline for every edit of a document (issue 14: every panel edit undoable). An entry
// is one user command: the document's facts before and after it, so undo and redo take back
// exactly what one command did, in the order the user did them — a planner edit (with the
// imported partitions the planner dissolved for it, which undo takes back with it), a changed
// preprocessing parameter, a fixed part, the view's look.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "engine/plan/problem_state.h"
#include "engine/preprocess/params.h"

namespace dismantle {

// What a user edits in a document, each fact with one owner: the problem state the planner
// plans (SPEC §2: the partition tree with its required flags, designations and fusions, the
// planner-fixed parts, erased relations) once there is a planner; the preprocessing parameters,
// whose fixed parts and separators the next preprocessing run fixes; the parts required before
// there is a planner (it takes them over); the view's look the workspace keeps (opaque JSON).
struct DocumentFacts {
  std::optional<ProblemState> problem;  // set when there is a planner
  PreprocessParams params;
  std::vector<char> required;  // per part, before there is a planner
  std::string look;
};

class EditHistory {
 public:
  struct Entry {
    std::string what;  // "fuse", "sigma", "background" ... (the log says what was undone)
    DocumentFacts before, after;
    bool coalescing = false;
  };
  // One edit; what could be redone is dropped. `coalesce`: when the last edit was the same kind
  // (`what`) and also coalescing, this one extends it (a slider dragged over many frames, a colour
  // picked, is one edit to undo).
  void record(std::string what, DocumentFacts before, DocumentFacts after, bool coalesce = false);
  // The edit to take back (its `before` is what to restore), moved to the redo list; null when
  // there is none.
  const Entry* undo();
  // The edit to do again (its `after`), moved back; null when there is none.
  const Entry* redo();
  bool canUndo() const { return !undo_.empty(); }
  bool canRedo() const { return !redo_.empty(); }
  std::size_t size() const { return undo_.size(); }
  // The document as opened or last saved: undoing back to it (or redoing up to it) leaves it
  // unmodified, as the unsaved-changes prompt sees it.
  void markSaved() { saved_ = undo_.size(); }
  bool atSaved() const { return saved_ == undo_.size(); }
  // The document changed in a way no edit here takes back (meshed again): no undo makes it unmodified.
  void forgetSaved() { saved_ = kLost; }
  void clear() { undo_.clear(), redo_.clear(), saved_ = 0; }

 private:
  static constexpr std::size_t kLost = ~std::size_t(0);  // the saved state can no longer be reached
  std::vector<Entry> undo_, redo_;
  std::size_t saved_ = 0;
};

}  // namespace dismantle
