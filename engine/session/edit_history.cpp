#include "engine/session/edit_history.h"

#include <utility>

namespace dismantle {

void EditHistory::record(std::string what, DocumentFacts before, DocumentFacts after, bool coalesce) {
  redo_.clear();
  if (saved_ > undo_.size()) saved_ = kLost;  // it was among the edits undone and now dropped
  if (coalesce && !undo_.empty() && undo_.back().coalescing && undo_.back().what == what) {
    if (saved_ == undo_.size()) saved_ = kLost;  // the saved state was this edit's old `after`
    undo_.back().after = std::move(after);
    return;
  }
  undo_.push_back(Entry{std::move(what), std::move(before), std::move(after), coalesce});
}

const EditHistory::Entry* EditHistory::undo() {
  if (undo_.empty()) return nullptr;
  redo_.push_back(std::move(undo_.back()));
  undo_.pop_back();
  return &redo_.back();
}

const EditHistory::Entry* EditHistory::redo() {
  if (redo_.empty()) return nullptr;
  undo_.push_back(std::move(redo_.back()));
  redo_.pop_back();
  return &undo_.back();
}

}  // namespace dismantle
