#include "ui/workbench/settings.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/core/error.h"
#include "engine/store/atomic_file.h"

namespace dismantle::ui {

namespace {
std::string absoluteNormal(const std::string& path) {
  std::error_code ec;
  const auto abs = std::filesystem::absolute(path, ec);
  return ec ? path : abs.lexically_normal().string();
}
}  // namespace

void Settings::removeRecent(const std::string& path) {
  const std::string absolute = absoluteNormal(path);
  recentFiles.erase(std::remove(recentFiles.begin(), recentFiles.end(), absolute), recentFiles.end());
}

void Settings::addRecent(const std::string& path) {
  const std::string absolute = absoluteNormal(path);
  recentFiles.erase(std::remove(recentFiles.begin(), recentFiles.end(), absolute), recentFiles.end());
  recentFiles.insert(recentFiles.begin(), absolute);
  if (recentFiles.size() > 10) recentFiles.resize(10);
}

std::string settingsPath() {
  namespace fs = std::filesystem;
  fs::path dir;
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg)
    dir = xdg;
  else if (const char* home = std::getenv("HOME"); home && *home)
    dir = fs::path(home) / ".config";
  else
    dir = fs::temp_directory_path();
  return (dir / "dismantle" / "workbench.json").string();
}

Settings loadSettings(const std::string& path) {
  Settings s;
  std::ifstream in(path);
  if (!in) return s;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (j.contains("layout")) s.layout = DockLayout::fromJson(j["layout"]);
    for (const auto& r : j.value("recent", nlohmann::json::array()))
      if (r.is_string()) s.recentFiles.push_back(r.get<std::string>());
    s.style = j.value("style", s.style);
    if (j.contains("ground") && j["ground"].is_boolean()) s.ground = j["ground"].get<bool>();
    if (j.contains("blur") && j["blur"].is_object()) {
      // A hand-edited value of the wrong type keeps the default, not the whole file's defaults.
      const auto& b = j["blur"];
      MotionBlurParams blur = s.explosionBlur;
      if (b.contains("frames") && b["frames"].is_number_integer()) blur.frames = b["frames"].get<int>();
      if (b.contains("persistence") && b["persistence"].is_number()) blur.persistence = b["persistence"].get<float>();
      s.explosionBlur = blur.clamped();
    }
    s.windowWidth = std::clamp(j.value("window_width", s.windowWidth), 640, 8192);
    s.windowHeight = std::clamp(j.value("window_height", s.windowHeight), 480, 8192);
    if (j.contains("up_axis_by_model") && j["up_axis_by_model"].is_object())
      for (const auto& [hash, up] : j["up_axis_by_model"].items())
        if (up == "y" || up == "z") s.upAxisByModel[hash] = up.get<std::string>();
  } catch (const std::exception&) {
    return Settings{};  // broken settings never stop the workbench
  }
  return s;
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  std::error_code ec;
  const std::filesystem::path target(path);
  if (target.has_parent_path()) std::filesystem::create_directories(target.parent_path(), ec);
  store::writeFileAtomically(path, text);  // the one rule for replacing a file (SPEC §8)
}

void saveSettings(const Settings& s, const std::string& path) {
  nlohmann::json j;
  j["layout"] = s.layout.toJson();
  j["recent"] = s.recentFiles;
  j["style"] = s.style;
  j["ground"] = s.ground;
  j["blur"] = {{"frames", s.explosionBlur.frames}, {"persistence", s.explosionBlur.persistence}};
  j["window_width"] = s.windowWidth;
  j["window_height"] = s.windowHeight;
  j["up_axis_by_model"] = s.upAxisByModel;
  writeFileAtomically(path, j.dump(2) + "\n");
}

}  // namespace dismantle::ui
