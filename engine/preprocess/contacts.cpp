#include "engine/preprocess/contacts.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <numeric>

#include "engine/core/error.h"
#include "engine/geometry/triangle_distance.h"
#include "engine/preprocess/stages.h"

namespace dismantle {

namespace {

TriangleVerts placed(const Mesh& m, std::uint32_t tri, const Vec3& offset) {
  const Tri& t = m.triangles[tri];
  return {m.vertices[t[0]] + offset, m.vertices[t[1]] + offset, m.vertices[t[2]] + offset};
}

// Box pruning happens in translated coordinates with rounding of its own, so it keeps a margin
// far above rounding error; the decisive test is the exact one on placed triangles.
double prunePad(const Aabb& a, const Aabb& b, double D) {
  const double m = std::max({a.lo.cwiseAbs().maxCoeff(), a.hi.cwiseAbs().maxCoeff(), b.lo.cwiseAbs().maxCoeff(),
                             b.hi.cwiseAbs().maxCoeff()});
  return D + 1e-9 * (m + D);
}

}  // namespace

bool meshesCloserThan(const Mesh& A, const Bvh& bvhA, const Vec3& offsetA, const Mesh& B, const Bvh& bvhB,
                      const Vec3& offsetB, double D) {
  if (A.triangles.empty() || B.triangles.empty() || !(D > 0)) return false;
  const double pad = prunePad(bvhA.bounds().translated(offsetA), bvhB.bounds().translated(offsetB), D);
  const double padSq = pad * pad, DSq = D * D;
  bool close = false;
  traversePairs(
      bvhA, bvhB,
      [&](const Aabb& a, const Aabb& b) { return boxDistanceSq(a.translated(offsetA), b.translated(offsetB)) <= padSq; },
      [&](std::uint32_t i, std::uint32_t j) {
        if (triangleTriangleDistanceSq(placed(A, i, offsetA), placed(B, j, offsetB)) < DSq) {
          close = true;
          return false;
        }
        return true;
      });
  return close;
}

// Polls ctx.cancelled() once per candidate pair and throws Cancelled.
std::vector<std::pair<int, int>> computeContacts(const Assembly& as, double D, TaskContext& ctx) {
  const int n = static_cast<int>(as.parts.size());
  std::vector<std::pair<int, int>> result;
  if (n < 2 || !(D > 0)) return result;
  ctx.progress(0.0, "contacts");
  // One tree per group shape, shared by its members (they differ by translation only, §3.3.3).
  std::vector<Bvh> trees(as.groups.size());
  tbb::parallel_for(std::size_t{0}, as.groups.size(), [&](std::size_t g) { trees[g] = Bvh::ofTriangles(as.groups[g].shape); });

  // Candidate pairs: world boxes closer than D (sweep along x over boxes sorted by lo.x).
  std::vector<Aabb> boxes(n);
  for (int i = 0; i < n; ++i) boxes[i] = as.partBox(i);
  std::vector<int> byLo(n);
  std::iota(byLo.begin(), byLo.end(), 0);
  std::sort(byLo.begin(), byLo.end(), [&](int a, int b) {
    return boxes[a].lo.x() < boxes[b].lo.x() || (boxes[a].lo.x() == boxes[b].lo.x() && a < b);
  });
  std::vector<std::pair<int, int>> candidates;
  const double pad = prunePad(as.bbox, as.bbox, D);
  for (int s = 0; s < n; ++s) {
    if ((s & 1023) == 0) ctx.throwIfCancelled();
    const int i = byLo[s];
    for (int u = s + 1; u < n; ++u) {
      const int j = byLo[u];
      if (boxes[j].lo.x() > boxes[i].hi.x() + pad) break;
      if (boxDistanceSq(boxes[i], boxes[j]) <= pad * pad) candidates.push_back({std::min(i, j), std::max(i, j)});
    }
  }
  std::sort(candidates.begin(), candidates.end());

  std::vector<std::uint8_t> touching(candidates.size(), 0);
  std::atomic<bool> stop{false};
  // Batches so that progress is reported from this (the calling) thread between them.
  const std::size_t batch = 4096;
  for (std::size_t b0 = 0; b0 < candidates.size(); b0 += batch) {
    ctx.progress(double(b0) / double(candidates.size()), "contacts");
    const std::size_t b1 = std::min(candidates.size(), b0 + batch);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(b0, b1, 4), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t k = r.begin(); k != r.end(); ++k) {
        if (stop.load(std::memory_order_relaxed)) return;
        if (ctx.cancelled()) {
          stop.store(true);
          return;
        }
        const auto [i, j] = candidates[k];
        const Part& a = as.parts[i];
        const Part& b = as.parts[j];
        touching[k] = meshesCloserThan(as.groups[a.group].shape, trees[a.group], a.offset, as.groups[b.group].shape,
                                       trees[b.group], b.offset, D);
      }
    });
    if (stop.load()) throw Cancelled();
  }
  for (std::size_t k = 0; k < candidates.size(); ++k)
    if (touching[k]) result.push_back(candidates[k]);
  ctx.progress(1.0, "contacts");
  return result;
}

}  // namespace dismantle
