#pragma once
// What the workbench remembers between runs: the docked layout, recent files, the rendering
// style, the ground grid and the window size. One JSON file in the user's config dir
// ($XDG_CONFIG_HOME/dismantle/workbench.json, else ~/.config/...), written atomically. A missing
// or broken file is not an error: defaults are used and the next save replaces it.
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "ui/layout/dock_layout.h"
#include "ui/render/motion_blur_params.h"

namespace dismantle::ui {

struct Settings {
  DockLayout layout;
  std::vector<std::string> recentFiles;  // most recent first, at most 10
  std::string style = "opaque";
  bool ground = true;  // the ground grid under the model (View > Ground, G)
  MotionBlurParams explosionBlur = kDefaultExplosionBlur;  // of the explosion preview (Display)
  int windowWidth = 1600;
  int windowHeight = 960;
  // The up axis the user chose in Display for a model ("y" or "z"), by model content hash: the
  // automatic choice cannot be right for every file (OBJ has no convention).
  std::map<std::string, std::string> upAxisByModel;

  void addRecent(const std::string& path);
  // A file that failed to open leaves the list (issue 21: Recent kept them).
  void removeRecent(const std::string& path);
};

std::string settingsPath();
Settings loadSettings(const std::string& path);
// Throws dismantle::Error when the file cannot be written.
void saveSettings(const Settings& settings, const std::string& path);

// Writes text to path atomically (store::writeFileAtomically: temporary file, fsync, rename),
// creating the folder first (settings go to a config folder that may not exist yet).
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace dismantle::ui
