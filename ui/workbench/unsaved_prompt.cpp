// The unsaved-changes prompt (issue 5): opening another file, closing or quitting with edits not
// saved asks first — Save (to the workspace it came from, else a file chosen now), Discard, or
// Cancel. Scripts call the commands directly and are never asked.
#include "ui/workbench/unsaved_prompt.h"

#include <imgui.h>

#include "ui/workbench/file_dialog.h"
#include "ui/workbench/workbench.h"

namespace dismantle::ui {

namespace {
constexpr const char* kPromptId = "Unsaved changes###unsaved";
}

void UnsavedPrompt::guard(bool unsaved, const std::string& what, std::function<void()> proceed) {
  if (!unsaved) {
    proceed();
    return;
  }
  what_ = what;
  proceed_ = std::move(proceed);
  pending_ = true;
}

std::function<void()> UnsavedPrompt::take() {
  auto proceed = std::move(proceed_);
  proceed_ = nullptr;
  pending_ = false;
  return proceed;
}

std::optional<UnsavedChoice> UnsavedPrompt::draw() {
  if (pending_ && !ImGui::IsPopupOpen(kPromptId)) ImGui::OpenPopup(kPromptId);
  if (!ImGui::BeginPopupModal(kPromptId, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return std::nullopt;
  ImGui::Text("The disassembly problem has edits that are not saved.");
  ImGui::Text("Save them before %s?", what_.c_str());
  ImGui::Spacing();
  std::optional<UnsavedChoice> choice;
  if (ImGui::Button("Save", ImVec2(100, 0))) choice = UnsavedChoice::Save;
  ImGui::SameLine();
  if (ImGui::Button("Discard", ImVec2(100, 0))) choice = UnsavedChoice::Discard;
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(100, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)))
    choice = UnsavedChoice::Cancel;
  if (choice || !proceed_) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
  return choice;
}

bool Workbench::hasUnsavedEdits() const { return doc_.modified && doc_.plan != nullptr; }

void Workbench::guardUnsaved(const std::string& what, std::function<void()> proceed) {
  unsaved_.guard(hasUnsavedEdits(), what, std::move(proceed));
}

void Workbench::resolveUnsaved(UnsavedChoice choice) {
  auto proceed = unsaved_.take();
  if (!proceed) return;
  switch (choice) {
    case UnsavedChoice::Cancel:
      return;
    case UnsavedChoice::Discard:
      proceed();
      return;
    case UnsavedChoice::Save:
      if (!doc_.workspacePath.empty()) {
        if (saveWorkspaceAs(doc_.workspacePath)) proceed();  // a failed save keeps everything open
      } else {
        fileDialog_->open(FileDialog::Mode::Save, "Save workspace", {".json"}, [this, proceed](const std::string& p) {
          if (saveWorkspaceAs(p)) proceed();
        });
      }
      return;
  }
}

void Workbench::requestQuitChecked() {
  guardUnsaved("quitting", [this] { quit_ = true; });
}

}  // namespace dismantle::ui
