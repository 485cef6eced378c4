#include "engine/store/static_info_cache.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "engine/preprocess/pipeline.h"
#include "engine/store/content_hash.h"
#include "engine/store/static_info_file.h"

namespace dismantle {
namespace {

namespace fs = std::filesystem;

fs::path cacheDir() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return fs::path(xdg) / "dismantle";
  if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".cache" / "dismantle";
  return fs::temp_directory_path() / "dismantle";
}

std::string fileStem(const std::string& modelHash) {
  std::string name = modelHash;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

}  // namespace

std::string paramsKey(const PreprocessParams& p) {
  // Exact bit patterns of the doubles (%a), names sorted: equal parameters, equal key.
  char numbers[256];
  std::snprintf(numbers, sizeof numbers, "%a %d %a %a %d %a %d %a", p.sigma, p.lambda, p.crackTolerance, p.fovDeg, p.res, p.contactD,
                p.stops, p.tolerance);
  std::string text = numbers;
  for (std::vector<std::string> names : {p.fixed, p.separators}) {
    std::sort(names.begin(), names.end());
    text += "|";
    for (const std::string& n : names) text += n + '\0';
  }
  text += "|";
  for (const Vec3& d : p.extraDirections) {
    std::snprintf(numbers, sizeof numbers, "%a %a %a;", d.x(), d.y(), d.z());
    text += numbers;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(store::fnv1a64(text)));
  return hex;
}

std::string staticInfoCachePath(const std::string& modelHash, const PreprocessParams& resolved) {
  return (cacheDir() / (fileStem(modelHash) + "-" + paramsKey(resolved) + ".dstat")).string();
}

std::string latestStaticInfoCachePath(const std::string& modelHash) {
  const std::string stem = fileStem(modelHash);
  std::error_code ec;
  std::string best;
  fs::file_time_type bestTime{};
  for (const auto& entry : fs::directory_iterator(cacheDir(), ec)) {
    const std::string name = entry.path().filename().string();
    // This model's files only: a STEP key meshed at 0.001 is a prefix of one meshed at 0.0015.
    if (entry.path().extension() != ".dstat" || (name.rfind(stem + "-", 0) != 0 && name != stem + ".dstat")) continue;
    const auto t = entry.last_write_time(ec);
    if (ec) continue;
    if (best.empty() || t > bestTime) best = entry.path().string(), bestTime = t;
  }
  return best;
}

std::shared_ptr<StaticInfo> loadCachedStaticInfo(const std::string& file, const std::string& modelHash,
                                                 const Assembly& as, std::string& why) {
  std::error_code ec;
  if (file.empty() || !fs::exists(file, ec)) {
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

bool servesPlanning(const PreprocessParams& made, const PreprocessParams& wanted) {
  PreprocessParams same = made;
  same.fixed = wanted.fixed;
  same.separators = wanted.separators;
  if (paramsKey(same) != paramsKey(wanted)) return false;
  const auto in = [](const std::vector<std::string>& names, const std::string& n) {
    return std::find(names.begin(), names.end(), n) != names.end();
  };
  for (const std::string& n : made.fixed)
    if (!in(wanted.fixed, n) && !in(wanted.separators, n)) return false;
  for (const std::string& n : made.separators)
    if (!in(wanted.separators, n)) return false;
  return true;
}

FoundStaticInfo findStaticInfo(const Assembly& as, const std::string& modelHash,
                               const std::optional<PreprocessParams>& params, const std::string& namedInfo) {
  FoundStaticInfo out;
  std::string key;
  if (params) {
    const PreprocessParams resolved = resolveParams(as, *params);
    key = paramsKey(resolved);
    out.file = staticInfoCachePath(modelHash, resolved);
  } else {
    out.file = latestStaticInfoCachePath(modelHash);
  }
  out.info = loadCachedStaticInfo(out.file, modelHash, as, out.note);
  if (!out.info && !namedInfo.empty()) {
    out.info = loadCachedStaticInfo(namedInfo, modelHash, as, out.note);
    if (out.info && params && paramsKey(out.info->params) != key) {
      out.info.reset();
      out.note = namedInfo + " was made with other preprocessing parameters";
    }
    if (out.info) out.file = namedInfo;
  }
  if (!out.info && params) {
    // Made before more parts were fixed: it serves planning, the planner fixes the others.
    const PreprocessParams wanted = resolveParams(as, *params);
    for (const std::string& file : {namedInfo, latestStaticInfoCachePath(modelHash)}) {
      if (file.empty()) continue;
      std::string why;
      auto info = loadCachedStaticInfo(file, modelHash, as, why);
      if (!info || !servesPlanning(info->params, wanted)) continue;
      out.info = std::move(info);
      out.file = file;
      out.fewerFixed = true;
      out.note = "made before some of the workspace's fixed parts or separators were marked: the planner holds them "
                 "fixed; preprocess again for their effect on the relations";
      break;
    }
  }
  return out;
}

std::string cacheStaticInfo(const std::string& modelHash, const StaticInfo& info) {
  const fs::path cache = staticInfoCachePath(modelHash, info.params);  // the resolved ones
  std::error_code ec;
  fs::create_directories(cache.parent_path(), ec);
  writeStaticInfo(cache.string(), info);
  return cache.string();
}

}  // namespace dismantle
