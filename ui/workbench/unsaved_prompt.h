#pragma once
// The unsaved-changes prompt (issue 5) as a small type of its own: the action waiting for an
// answer (opening another file, closing, quitting) and the modal that asks. What Save means
// (the workspace it came from, else a file chosen now) stays with the workbench.
#include <functional>
#include <optional>
#include <string>

namespace dismantle::ui {

enum class UnsavedChoice { Save, Discard, Cancel };

class UnsavedPrompt {
 public:
  // Runs `proceed` now when nothing is unsaved, else holds it until the prompt is answered.
  void guard(bool unsaved, const std::string& what, std::function<void()> proceed);
  bool open() const { return proceed_ != nullptr; }
  // The held action, handed over once (null when none is held); the prompt closes.
  std::function<void()> take();
  // The modal, while an action is held; the choice made in this frame, if any.
  std::optional<UnsavedChoice> draw();

 private:
  std::string what_;  // "quitting", "opening another file" ...
  std::function<void()> proceed_;
  bool pending_ = false;  // to be opened as a popup in the next frame
};

}  // namespace dismantle::ui
