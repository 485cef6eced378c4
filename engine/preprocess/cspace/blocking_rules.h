#pragma once
// The rules of the blocking stage (blocking.cpp runs them for every backend; blocking.h documents
// the contract): the box prefilter (§3.3.5.4), fixed-part occlusion with its dead samples and
// stops filled conservatively (SPEC §3.8), and what a pair's result holds. Kept apart from the
// orchestration so the device prefilter (gpu/cuda_prefilter.cu) shares the pair types.
#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "engine/assembly/assembly.h"
#include "engine/preprocess/static_info.h"

namespace dismantle::cspace {

// Per singular action of one part: its res² sample directions, 3 doubles each (SPEC §3.6).
using SampleRays = std::vector<std::vector<double>>;

// The sample directions of every part's singular actions; clears every blocker list of info,
// which the stage then fills.
std::vector<SampleRays> prepareSampleRays(StaticInfo& info);

// World boxes of the shrunk parts and the padding that keeps every box test conservative.
struct PartBoxes {
  std::vector<Aabb> boxes;
  double pad = 0;
};
PartBoxes shrunkPartBoxes(const Assembly& as, const StaticInfo& info);

// Box-prefilter candidates of one ordered part pair (A moving, B blocking).
struct PairTask {
  int a = 0, b = 0;
  std::vector<SampleMask> sing;          // per singular action: box-candidate samples
  std::vector<std::uint8_t> prim;        // per dual: primary ray meets the box C-space
  std::vector<std::pair<int, int>> sec;  // per dual: box-candidate stops [first, last]; first > last = none
};

// Fills t for (a, b); false when no action has a candidate.
bool prefilterPair(const StaticInfo& info, const std::vector<SampleRays>& rays, const PartBoxes& boxes, int a, int b,
                   PairTask& t);

// One pair's relations, per action of A.
struct PairResult {
  std::vector<SampleMask> masks;              // per singular action
  std::vector<int> first;                     // per dual: first blocked stop, −1 = not a primary blocker
  std::vector<std::vector<StopRange>> stops;  // per dual
};

// Per moving part: what fixed parts make dead for good (SPEC §3.8).
struct DeadInfo {
  std::vector<SampleMask> sing;                 // per singular action
  std::vector<int> fFix;                        // per dual: min first blocked stop of fixed parts (n if none)
  std::vector<std::vector<std::uint64_t>> sec;  // per dual: stops with a fixed secondary blocker
  bool deadStop(int dual, int k) const { return k >= fFix[dual] || ((sec[dual][k >> 6] >> (k & 63)) & 1); }
};
DeadInfo deadFromFixed(const PartActions& acts, int n);
void addFixedResult(DeadInfo& d, const PairResult& r);

// The last stop a primary query of dual k needs: below the fixed parts' first blocked stop.
inline int primaryLastStop(const DeadInfo* dead, std::size_t k, int n) {
  return std::min(n - 1, dead ? dead->fFix[k] - 1 : n - 1);
}

// Whether any query of the pair is still live (a pair with none needs no C-space).
bool hasLiveWork(const PairTask& t, const DeadInfo* dead, int n);

// The conservative part only: every dead box candidate counts as blocked.
PairResult deadOnly(const StaticInfo& info, const PairTask& t, const DeadInfo& dead);

// Appends stop k to sorted, disjoint ranges (k ascending).
void appendStop(std::vector<StopRange>& r, int k);

}  // namespace dismantle::cspace
