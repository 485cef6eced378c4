#pragma once
// Static assembly information (§3.2): everything preprocessing computes, in memory. This is the
// contract between the preprocessing stages (CPU reference and CUDA), the store (one versioned,
// checksummed file) and the planner. Sparse by construction: only positive blocking relations
// are stored, sorted by blocker part index.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "engine/geometry/mesh.h"
#include "engine/preprocess/params.h"

namespace dismantle {

// Bit k = j·res + i is set iff moving along sample (i,j) of the frustum hits the blocker
// (including already overlapping it). Centre sample (the direction itself): k = (res²−1)/2.
using SampleMask = std::uint64_t;
inline SampleMask fullMask(int res) {
  const int n = res * res;
  return n >= 64 ? ~SampleMask{0} : ((SampleMask{1} << n) - 1);
}
inline int centreSample(int res) { return (res * res - 1) / 2; }

struct SingularBlocker {
  int part = 0;
  SampleMask mask = 0;  // never 0 (a zero mask is not stored)
};

// Singular translation S(d) of one part (§3.3.5.2).
struct SingularAction {
  Vec3 dir = Vec3::Zero();  // unit
  std::vector<SingularBlocker> blockers;  // ascending part
};

struct StopRange {
  int first = 0;  // inclusive
  int last = 0;   // inclusive
};

struct PrimaryBlocker {
  int part = 0;
  // max(1, ⌈t*/Δ⌉), t* = first contact distance along the primary direction: stops k with
  // k >= firstBlockedStop are unreachable while this part is present (§3.3.5.3).
  int firstBlockedStop = 1;
};

struct SecondaryBlocker {
  int part = 0;
  std::vector<StopRange> stops;  // stops k whose secondary motion hits this part; sorted, disjoint
};

// Dual translation D(p, s), p ⊥ s, with its dual chain of n stops at k·Δ (§3.3.5.3).
struct DualAction {
  Vec3 primary = Vec3::Zero();
  Vec3 secondary = Vec3::Zero();
  std::vector<PrimaryBlocker> primaryBlockers;      // ascending part
  std::vector<SecondaryBlocker> secondaryBlockers;  // ascending part
};

// All evaluated actions of one movable part; empty for fixed parts (§3.3.1).
struct PartActions {
  std::vector<Vec3> directions;  // the part's direction set (SPEC §3.4), unit, duplicates removed
  std::vector<SingularAction> singular;
  std::vector<DualAction> dual;
};

// Same directions and every blocking relation the same, in the same order: what bit-identical
// backends (SPEC §3) and batchings of the blocking stage must give.
bool sameRelations(const PartActions& x, const PartActions& y);
bool sameRelations(const std::vector<PartActions>& x, const std::vector<PartActions>& y);

struct StaticInfo {
  static constexpr int kFormatVersion = 3;  // 2: crack tolerance in the parameters; 3: tolerance τ

  PreprocessParams params;       // as used (contactD resolved to its value)
  std::string modelHash;         // content hash of the model file the info was computed from
  std::string modelFile;         // path as given (informational)
  std::string backendUsed;       // "cpu" or "cuda"
  double diameter = 0;           // L
  double delta = 0;              // Δ = L / n
  // Per part, as in the assembly: the file is self-describing (`blocking --json`, `info`) and can
  // be checked against the model it is used with.
  std::vector<std::string> partNames;
  std::vector<int> partGroups;
  std::vector<bool> fixed;       // per part (separators included)
  std::vector<bool> separator;   // per part
  std::vector<Mesh> shrunkShapes;  // per group: shrunk representative, group frame (like PartGroup::shape)
  std::vector<std::pair<int, int>> contacts;  // i < j, ascending
  std::vector<PartActions> actions;           // per part
  std::vector<std::pair<int, int>> unities;   // i < j, ascending (§4.1.5.4)
  std::vector<std::string> warnings;
};

}  // namespace dismantle
