// Consistency checks, atomic writing and verified reading of the static-information file.
#include "engine/store/static_info_file.h"

#include <cmath>
#include <fstream>

#include "engine/core/error.h"
#include "engine/store/atomic_file.h"

namespace dismantle {
namespace {

constexpr std::size_t kMaxFileBytes = std::size_t{8} << 30;  // far above the 50 MB target at 512 parts

std::string at(const char* what, std::size_t p) { return std::string(what) + " of part " + std::to_string(p); }

template <class Blocker>
std::string checkAscending(const std::vector<Blocker>& blockers, std::size_t self, int n, const char* what) {
  for (std::size_t k = 0; k < blockers.size(); ++k) {
    const int b = blockers[k].part;
    if (b < 0 || b >= n || b == static_cast<int>(self) || (k > 0 && blockers[k - 1].part >= b))
      return at(what, self) + ": blocker " + std::to_string(b) + " out of range, self or not ascending";
  }
  return {};
}

std::string checkPairs(const std::vector<std::pair<int, int>>& pairs, int n, const char* what) {
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto [i, j] = pairs[k];
    if (i < 0 || i >= j || j >= n || (k > 0 && pairs[k - 1] >= pairs[k]))
      return std::string(what) + ": pair (" + std::to_string(i) + ", " + std::to_string(j) + ") out of order or range";
  }
  return {};
}

std::string checkActions(const PartActions& a, std::size_t self, int n, const PreprocessParams& params) {
  for (const Vec3& d : a.directions)
    if (!d.allFinite()) return at("a direction", self) + " is not finite";
  const SampleMask allSamples = fullMask(params.res);
  for (const SingularAction& s : a.singular) {
    if (!s.dir.allFinite()) return at("a singular direction", self) + " is not finite";
    if (std::string e = checkAscending(s.blockers, self, n, "singular blockers"); !e.empty()) return e;
    for (const SingularBlocker& b : s.blockers)
      if (b.mask == 0 || (b.mask & ~allSamples) != 0) return at("a singular mask", self) + " is empty or has bits beyond res²";
  }
  for (const DualAction& d : a.dual) {
    if (!d.primary.allFinite() || !d.secondary.allFinite()) return at("a dual direction", self) + " is not finite";
    if (std::string e = checkAscending(d.primaryBlockers, self, n, "primary blockers"); !e.empty()) return e;
    for (const PrimaryBlocker& b : d.primaryBlockers)
      if (b.firstBlockedStop < 1) return at("a first blocked stop", self) + " is below 1";
    if (std::string e = checkAscending(d.secondaryBlockers, self, n, "secondary blockers"); !e.empty()) return e;
    for (const SecondaryBlocker& b : d.secondaryBlockers) {
      int previousLast = -1;
      for (const StopRange& s : b.stops) {
        if (s.first <= previousLast || s.last < s.first || s.last >= params.stops)
          return at("a secondary stop range", self) + " is out of order or beyond the last stop";
        previousLast = s.last;
      }
    }
  }
  return {};
}

}  // namespace

std::string validateStaticInfo(const StaticInfo& info) {
  if (std::string e = info.params.validate(); !e.empty()) return "parameters: " + e;
  const std::size_t n = info.partNames.size();
  if (info.partGroups.size() != n || info.fixed.size() != n || info.separator.size() != n || info.actions.size() != n)
    return "per-part lists differ in length";
  if (!std::isfinite(info.diameter) || info.diameter < 0 || !std::isfinite(info.delta) || info.delta < 0)
    return "diameter or delta is not a finite non-negative number";
  const int groups = static_cast<int>(info.shrunkShapes.size());
  for (std::size_t p = 0; p < n; ++p) {
    if (info.partGroups[p] < 0 || info.partGroups[p] >= groups) return at("the group", p) + " is out of range";
    if (info.separator[p] && !info.fixed[p]) return "separator part " + std::to_string(p) + " is not fixed";
  }
  for (std::size_t g = 0; g < info.shrunkShapes.size(); ++g)
    if (std::string e = info.shrunkShapes[g].validate(); !e.empty()) return "shrunk shape " + std::to_string(g) + ": " + e;
  if (std::string e = checkPairs(info.contacts, static_cast<int>(n), "contacts"); !e.empty()) return e;
  if (std::string e = checkPairs(info.unities, static_cast<int>(n), "unities"); !e.empty()) return e;
  for (std::size_t p = 0; p < n; ++p)
    if (std::string e = checkActions(info.actions[p], p, static_cast<int>(n), info.params); !e.empty()) return e;
  return {};
}

void writeStaticInfo(const std::string& path, const StaticInfo& info) {
  if (std::string problem = validateStaticInfo(info); !problem.empty())
    throw Error(path + ": refusing to write inconsistent static information: " + problem);
  store::writeFileAtomically(path, encodeStaticInfo(info));
}

StaticInfo readStaticInfo(const std::string& path, const std::optional<std::string>& expectedModelHash) {
  StaticInfo info = decodeStaticInfo(store::readWholeFile(path, kMaxFileBytes), path);
  if (expectedModelHash) checkModelHash(info, path, *expectedModelHash);
  return info;
}

void checkModelHash(const StaticInfo& info, const std::string& file, const std::string& modelHash) {
  if (info.modelHash != modelHash)
    throw InputError(file, "stale static information: computed from a model with hash " + info.modelHash +
                               ", but the model now has hash " + modelHash + "; run `dismantle preprocess` again");
}

bool isStaticInfoFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[kStaticInfoMagic.size()] = {};
  return in.read(magic, sizeof magic) && std::string_view(magic, sizeof magic) == kStaticInfoMagic;
}

void checkStaticInfoMatches(const StaticInfo& info, const Assembly& as, const std::string& file) {
  if (info.partNames.size() != as.parts.size())
    throw InputError(file, "static information describes " + std::to_string(info.partNames.size()) + " parts, the model " +
                               as.file + " has " + std::to_string(as.parts.size()));
  if (info.shrunkShapes.size() != as.groups.size())
    throw InputError(file, "static information describes " + std::to_string(info.shrunkShapes.size()) +
                               " part groups, the model " + as.file + " has " + std::to_string(as.groups.size()));
  for (const Part& p : as.parts)
    if (info.partNames[p.index] != p.name || info.partGroups[p.index] != p.group)
      throw InputError(file, "part " + std::to_string(p.index) + " is '" + info.partNames[p.index] + "' here but '" + p.name +
                                 "' in the model " + as.file);
}

}  // namespace dismantle
