#include "engine/io/model_key.h"

#include <charconv>
#include <cstdio>

#include "engine/core/error.h"
#include "engine/store/content_hash.h"
#include "engine/store/static_info_file.h"

namespace dismantle {
namespace {

constexpr std::string_view kMeshTag = "+mesh:";

// Shortest text that reads back to the same double, so equal options give equal keys.
std::string exact(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string describe(const Tessellation& t) {
  char line[160];
  std::snprintf(line, sizeof line, "deflection %g of each part's size, angle %g rad", t.deflection, t.angle);
  return line;
}

}  // namespace

std::string contentOfKey(const std::string& key) { return key.substr(0, key.find(kMeshTag)); }

std::string modelHash(const std::string& path, const LoadOptions& options) {
  std::string key = store::modelContentHash(path);
  if (isTessellatedFormat(path))
    key += std::string(kMeshTag) + exact(options.tessellation.deflection) + "," + exact(options.tessellation.angle);
  return key;
}

std::optional<Tessellation> tessellationOfKey(const std::string& key) {
  const std::size_t at = key.find(kMeshTag);
  if (at == std::string::npos) return std::nullopt;
  // Hostile input (a damaged or foreign file's key): anything but "D,A" is no tessellation.
  const char* p = key.data() + at + kMeshTag.size();
  const char* end = key.data() + key.size();
  Tessellation t;
  auto r = std::from_chars(p, end, t.deflection);
  if (r.ec != std::errc() || r.ptr == end || *r.ptr != ',') return std::nullopt;
  r = std::from_chars(r.ptr + 1, end, t.angle);
  if (r.ec != std::errc() || r.ptr != end) return std::nullopt;
  return t;
}

void checkModelKey(const StaticInfo& info, const std::string& file, const std::string& key) {
  if (info.modelHash == key) return;
  const std::optional<Tessellation> made = tessellationOfKey(info.modelHash), now = tessellationOfKey(key);
  if (made && now && contentOfKey(info.modelHash) == contentOfKey(key))
    throw InputError(file, "static information made with another tessellation of this model (" + describe(*made) +
                               "; now " + describe(*now) + "): pass --deflection " + exact(made->deflection) +
                               (made->angle != now->angle ? " --mesh-angle " + exact(made->angle) : std::string()) +
                               " to use it, or run `dismantle preprocess` again with the new values");
  checkModelHash(info, file, key);
}

}  // namespace dismantle
