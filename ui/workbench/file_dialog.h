#pragma once
// An ImGui-drawn file dialog (no native dialogs on a bare X server): folders first, files
// filtered by extension, a path field that accepts typed paths, recent files on the side.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace dismantle::ui {

class FileDialog {
 public:
  enum class Mode { Open, Save };
  // Files a dialog lists beyond their extension (issue 21: not every .json is a workspace).
  using Accept = std::function<bool(const std::filesystem::path&)>;
  // Opens the dialog; onChosen runs with the chosen path when the user confirms. Files are listed
  // when their extension is one of `extensions` (empty: any) and `accept` (empty: any) takes them.
  void open(Mode mode, std::string title, std::vector<std::string> extensions,
            std::function<void(const std::string&)> onChosen, const std::vector<std::string>& recent = {},
            Accept accept = {});
  // Shows `folder` (the dialog starts in the working directory, then where the user went).
  void showFolder(const std::filesystem::path& folder);
  // What is listed now: folders first, then files, by name.
  const std::vector<std::filesystem::directory_entry>& entries() const { return entries_; }
  // Draws the dialog when open; call once per frame.
  void draw();
  bool isOpen() const { return open_; }

 private:
  void refresh();
  Mode mode_ = Mode::Open;
  bool open_ = false, justOpened_ = false;
  std::string title_;
  std::vector<std::string> extensions_, recent_;
  std::function<void(const std::string&)> onChosen_;
  Accept accept_;
  std::filesystem::path folder_;
  std::string pathField_;
  std::vector<std::filesystem::directory_entry> entries_;
  std::string error_;
};

}  // namespace dismantle::ui
