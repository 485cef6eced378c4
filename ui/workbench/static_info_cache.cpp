#include "ui/workbench/static_info_cache.h"

#include <cstdlib>
#include <filesystem>

#include "engine/store/static_info_file.h"

namespace dismantle::ui {

std::string staticInfoCachePath(const std::string& modelHash) {
  namespace fs = std::filesystem;
  fs::path dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
    dir = xdg;
  else if (const char* home = std::getenv("HOME"); home && *home)
    dir = fs::path(home) / ".cache";
  else
    dir = fs::temp_directory_path();
  std::string name = modelHash;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return (dir / "dismantle" / (name + ".dstat")).string();
}

std::shared_ptr<StaticInfo> loadCachedStaticInfo(const std::string& file, const std::string& modelHash,
                                                 const Assembly& as, std::string& why) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) {
    why = "no cached static information";
    return nullptr;
  }
  try {
    auto info = std::make_shared<StaticInfo>(readStaticInfo(file, modelHash));
    checkStaticInfoMatches(*info, as, file);
    return info;
  } catch (const std::exception& e) {
    why = e.what();  // broken or stale cache: preprocess again, never crash
    return nullptr;
  }
}

}  // namespace dismantle::ui
