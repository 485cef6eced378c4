#include "ui/workbench/file_dialog.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>

namespace dismantle::ui {

namespace fs = std::filesystem;

void FileDialog::open(Mode mode, std::string title, std::vector<std::string> extensions,
                      std::function<void(const std::string&)> onChosen, const std::vector<std::string>& recent,
                      Accept accept) {
  mode_ = mode;
  accept_ = std::move(accept);
  title_ = std::move(title);
  extensions_ = std::move(extensions);
  onChosen_ = std::move(onChosen);
  recent_ = recent;
  std::error_code ec;
  if (folder_.empty()) folder_ = fs::current_path(ec);
  pathField_.clear();
  error_.clear();
  open_ = justOpened_ = true;
  refresh();
}

void FileDialog::showFolder(const fs::path& folder) {
  folder_ = folder;
  refresh();
}

void FileDialog::refresh() {
  entries_.clear();
  std::error_code ec;
  for (fs::directory_iterator it(folder_, fs::directory_options::skip_permission_denied, ec), end; !ec && it != end;
       it.increment(ec)) {
    const auto& e = *it;
    const std::string name = e.path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code ec2;
    if (e.is_directory(ec2)) {
      entries_.push_back(e);
      continue;
    }
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if ((extensions_.empty() || std::find(extensions_.begin(), extensions_.end(), ext) != extensions_.end()) &&
        (!accept_ || accept_(e.path())))
      entries_.push_back(e);
  }
  if (ec) error_ = folder_.string() + ": " + ec.message();
  std::sort(entries_.begin(), entries_.end(), [](const auto& a, const auto& b) {
    std::error_code x, y;
    const bool da = a.is_directory(x), db = b.is_directory(y);
    if (da != db) return da;
    return a.path().filename() < b.path().filename();
  });
}

void FileDialog::draw() {
  if (!open_) return;
  if (justOpened_) {
    ImGui::OpenPopup(title_.c_str());
    justOpened_ = false;
  }
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowSize(ImVec2(std::min(760.0f, display.x - 40), std::min(520.0f, display.y - 40)), ImGuiCond_Appearing);
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  bool keep = true;
  if (!ImGui::BeginPopupModal(title_.c_str(), &keep)) {
    open_ = keep && open_;
    return;
  }
  std::string chosen;
  if (ImGui::Button("Up")) {
    folder_ = folder_.parent_path();
    refresh();
  }
  ImGui::SameLine();
  ImGui::TextUnformatted(folder_.string().c_str());
  const float footer = ImGui::GetFrameHeightWithSpacing() * 2.2f;
  const float sideWidth = recent_.empty() ? 0.0f : 220.0f;
  if (!recent_.empty()) {
    ImGui::BeginChild("recent", ImVec2(sideWidth, -footer), true);
    ImGui::TextDisabled("Recent");
    for (const std::string& r : recent_) {
      const std::string label = fs::path(r).filename().string() + "##" + r;
      if (ImGui::Selectable(label.c_str())) pathField_ = r;
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", r.c_str());
      if (ImGui::IsItemHovered() && ImGui::IsMouseDoubleClicked(0)) chosen = r;
    }
    ImGui::EndChild();
    ImGui::SameLine();
  }
  ImGui::BeginChild("entries", ImVec2(0, -footer), true);
  fs::path enter;
  for (const auto& e : entries_) {
    std::error_code ec;
    const bool dir = e.is_directory(ec);
    const std::string name = e.path().filename().string();
    const std::string label = (dir ? "[dir]  " : "       ") + name;
    if (ImGui::Selectable(label.c_str(), pathField_ == e.path().string(), ImGuiSelectableFlags_AllowDoubleClick)) {
      if (dir && ImGui::IsMouseDoubleClicked(0))
        enter = e.path();
      else if (!dir) {
        pathField_ = e.path().string();
        if (ImGui::IsMouseDoubleClicked(0)) chosen = pathField_;
      }
    }
  }
  ImGui::EndChild();
  if (!enter.empty()) {
    folder_ = enter;
    refresh();
  }
  ImGui::SetNextItemWidth(-190);
  const bool entered = ImGui::InputText("##path", &pathField_, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  if (ImGui::Button(mode_ == Mode::Open ? "Open" : "Save", ImVec2(85, 0)) || entered) {
    std::error_code ec;
    if (!pathField_.empty() && fs::is_directory(pathField_, ec)) {
      folder_ = pathField_;
      pathField_.clear();
      refresh();
    } else if (!pathField_.empty()) {
      fs::path p(pathField_);
      chosen = p.is_absolute() ? p.string() : (folder_ / p).string();
    }
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(85, 0))) {
    open_ = false;
    ImGui::CloseCurrentPopup();
  }
  if (!error_.empty()) ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "%s", error_.c_str());
  if (!chosen.empty()) {
    open_ = false;
    ImGui::CloseCurrentPopup();
    auto callback = onChosen_;
    ImGui::EndPopup();
    if (callback) callback(chosen);
    return;
  }
  ImGui::EndPopup();
  if (!keep) open_ = false;
}

}  // namespace dismantle::ui
