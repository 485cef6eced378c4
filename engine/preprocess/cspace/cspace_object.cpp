#include "engine/preprocess/cspace/cspace_object.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <initializer_list>
#include <limits>

#include <tbb/parallel_for.h>

#include "engine/geometry/morton.h"
#include "engine/preprocess/cspace/candidate_rules_impl.h"
#include "engine/preprocess/cspace/culling_impl.h"
#include "engine/preprocess/cspace/face_edge_sign.h"
#include "engine/preprocess/cspace/query_region.h"
#include "engine/preprocess/memory_limit.h"

namespace dismantle::cspace {
namespace {

// What one slice of a candidate scan keeps (CSpaceObject::build).
struct ScanChunk {
  std::vector<CPrim> prims;
  CullStats stats;            // tested counts
  std::uint64_t kept = 0;     // candidates that passed the rules (degenerate ones included)
  std::uint64_t quads = 0;    // edge–edge candidates kept
};

// Runs scan(begin, end, chunk) over [0, n) in slices, in parallel when the scan is long enough
// to pay for it: one group pair's obstacle can hold most of a stage's work (the 512-part engine's
// crankcase pairs), and a serial build left the other cores idle. The slices are fixed by n
// alone and returned in order, so the kept primitives are the serial scan's, in its order.
// Each slice charges what it kept to the allowance, when there is one (memory_limit.h): a slice
// is at most 1/256 of the scan, so the batch stops within a slice of its limit. `kept` counts the
// obstacle's primitives over its scans, for the message.
template <class Scan>
std::vector<ScanChunk> scanInChunks(std::size_t n, ObstacleAllowance* allowance, std::atomic<std::uint64_t>& kept,
                                    Scan&& scan) {
  // At least 64 faces or edges per slice, at most 256 slices (each has its own scratch buffers).
  const std::size_t slice = std::max<std::size_t>(64, (n + 255) / 256);
  const std::size_t slices = n == 0 ? 0 : (n + slice - 1) / slice;
  std::vector<ScanChunk> out(slices);
  auto run = [&](std::size_t k) {
    scan(k * slice, std::min(n, (k + 1) * slice), out[k]);
    const std::uint64_t total = kept += out[k].prims.size();
    if (allowance && !allowance->charge(out[k].prims.size())) throw ObstacleAllowanceExceeded{total};
  };
  if (slices == 1) run(0);
  if (slices > 1) tbb::parallel_for(std::size_t{0}, slices, run);
  return out;
}

// The kept primitive's drop axis (candidate_rules_impl.h), -1 if degenerate.
int chooseDropAxis(const MeshTopology& A, const MeshTopology& B, const CPrim& p) {
  return cspace::chooseDropAxis(B.vertex(p.b[0]), B.vertex(p.b[1]), B.vertex(p.b[2]), A.vertex(p.a[0]),
                                A.vertex(p.a[1]), A.vertex(p.a[2]));
}

bool rule1Keeps(const MeshTopology& X, const FaceData& fd, const MeshTopology& Y, std::uint32_t y) {
  return cspace::rule1Keeps(X.orientation, fd, Y.xyz.data(), Y.nbr.data(), Y.nbrStart[y], Y.nbrStart[y + 1], y);
}

bool surfaceRule1Keeps(const FaceData& fd, const MeshTopology& Y, std::uint32_t y) {
  return cspace::surfaceRule1Keeps(fd, Y.xyz.data(), Y.nbr.data(), Y.nbrStart[y], Y.nbrStart[y + 1], y);
}

}  // namespace

TriPoints CSpaceObject::points(const CPrim& p) const { return pointsOf(view(), p); }

CSpaceObject CSpaceObject::build(const MeshTopology& A, const MeshTopology& B, bool cull, CullStats* stats,
                                 bool buckets, const QueryRegion* region, ObstacleAllowance* allowance) {
  CSpaceObject cs;
  std::atomic<std::uint64_t> keptSoFar{0};
  cs.a_ = &A;
  cs.b_ = &B;
  // Closed solids get Li & McMains' rules (doCull); any pair with an open or non-manifold mesh gets
  // the weaker surface rules, which only drop a primitive whose contact crosses (culling_impl.h).
  const bool doCull = cull && A.cullable && B.cullable;
  const bool surfaceCull = cull && !doCull;
  CullStats st;

  st.candidateTriangles = static_cast<std::uint64_t>(B.triangles.size()) * A.vertexCount() +
                          static_cast<std::uint64_t>(A.triangles.size()) * B.vertexCount();
  st.candidateQuads = static_cast<std::uint64_t>(A.edges.size()) * B.edges.size();
  // Vertices of Y that may pass rule 1 against face f of X: with the Gauss-map buckets, the convex
  // ones whose normal-cone cap contains −n_f (rule 1 needs n_f·e >= 0 over Y's edges at the vertex,
  // i.e. −n_f in the vertex's normal cone) and the non-convex ones whose unoriented cone cap
  // contains ±n_f. The surface rule keeps face f only if ±n_f lies in the vertex's unoriented cone
  // (surface_gauss.h).
  // With a query region, whole groups and chunks of a bucket (spatially close vertices,
  // gauss_map.h) whose primitives no query reaches are left out unlisted: chunkReached(box).
  auto vertexCandidates = [&](const MeshTopology& X, std::size_t f, const MeshTopology& Y,
                              std::vector<std::uint32_t>& cand, auto&& chunkReached, std::uint64_t& pruned) {
    cand.clear();
    const double* n = &X.faceNormal[3 * f];
    if (!cull || !buckets || (n[0] == 0 && n[1] == 0 && n[2] == 0)) {
      for (std::uint32_t v = 0; v < Y.vertexCount(); ++v) cand.push_back(v);
      return;
    }
    auto add = [&](const GaussBuckets& g, const double* dir) {
      for (const int list : {GaussBuckets::cellOf(dir), GaussBuckets::kAlways})
        g.forChunks(list, chunkReached, [&](const std::uint32_t* b, const std::uint32_t* e, bool kept) {
          if (kept) cand.insert(cand.end(), b, e);
          else pruned += static_cast<std::uint64_t>(e - b);
        });
    };
    // symmetric caps: the cell of n is enough (their buckets hold the antipodes)
    if (surfaceCull) return add(Y.surfaceVertexBuckets, n);
    const double neg[3] = {-n[0], -n[1], -n[2]};
    add(Y.vertexBuckets, neg);
    add(Y.nonConvexVertexBuckets, n);
  };
  // Degenerate primitives (zero area) are covered by the closures of their neighbours. The order
  // of primitives does not matter: the BVH reorders them and every query is order-independent.
  auto keep = [&](ScanChunk& out, const CPrim& q) {
    ++out.kept;
    CPrim p = q;
    p.dropAxis = chooseDropAxis(A, B, p);
    if (p.dropAxis >= 0) out.prims.push_back(p);
  };
  // face(X) ⊕ vertex(−Y) for X's faces [begin, end): X = B gives face(B) + vertex(−A), X = A gives
  // vertex(B) + face(−A) (the primitive's b/a roles swap).
  // Boxes of C-space primitives for the query region: b − a over both point sets.
  auto reachable = [&](const double* bLo, const double* bHi, const double* aLo, const double* aHi) {
    const double lo[3] = {bLo[0] - aHi[0], bLo[1] - aHi[1], bLo[2] - aHi[2]};
    const double hi[3] = {bHi[0] - aLo[0], bHi[1] - aLo[1], bHi[2] - aLo[2]};
    return region->mayMeet(lo, hi);
  };
  auto boxOf = [](const MeshTopology& m, std::initializer_list<std::uint32_t> vs, double* lo, double* hi) {
    for (int c = 0; c < 3; ++c) lo[c] = std::numeric_limits<double>::infinity(), hi[c] = -lo[c];
    for (std::uint32_t v : vs)
      for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], m.vertex(v)[c]), hi[c] = std::max(hi[c], m.vertex(v)[c]);
  };
  double boxA[6], boxB[6];  // lo, hi of each representative
  if (region) {
    A.bounds(boxA, boxA + 3);
    B.bounds(boxB, boxB + 3);
  }
  auto faceVertex = [&](const MeshTopology& X, const MeshTopology& Y, bool xIsB) {
    const double* boxY = xIsB ? boxA : boxB;
    return scanInChunks(X.triangles.size(), allowance, keptSoFar, [&](std::size_t begin, std::size_t end, ScanChunk& out) {
      std::vector<std::uint32_t> cand;
      double fLo[3], fHi[3];
      for (std::size_t fi = begin; fi < end; ++fi) {
        const Tri& f = X.triangles[fi];
        if (region) {  // no primitive of this face can be reached: skip its candidates unlisted
          boxOf(X, {f[0], f[1], f[2]}, fLo, fHi);
          if (xIsB ? !reachable(fLo, fHi, boxY, boxY + 3) : !reachable(boxY, boxY + 3, fLo, fHi)) continue;
        }
        const FaceData fd = faceData(X.vertex(f[0]), X.vertex(f[1]), X.vertex(f[2]));
        auto chunkReached = [&](const double* box) {
          if (!region) return true;
          return xIsB ? reachable(fLo, fHi, box, box + 3) : reachable(box, box + 3, fLo, fHi);
        };
        vertexCandidates(X, fi, Y, cand, chunkReached, out.stats.prunedTriangles);
        out.stats.testedTriangles += cand.size();
        // The bucket's cell is coarser than the vertices' caps: test each cap first (CapReach).
        const double* n = &X.faceNormal[3 * fi];
        const double negN[3] = {-n[0], -n[1], -n[2]};
        const bool capTest = cull && buckets && (n[0] != 0 || n[1] != 0 || n[2] != 0);
        const std::vector<CapReach>& reach = doCull ? Y.vertexReach : Y.surfaceVertexReach;
        auto unreached = [&](std::uint32_t v) {
          if (!region) return false;
          const double* y = Y.vertex(v);
          if (xIsB ? reachable(fLo, fHi, y, y) : reachable(y, y, fLo, fHi)) return false;
          ++out.stats.prunedTriangles;
          return true;
        };
        for (std::uint32_t v : cand) {
          if (capTest && !reach[v].mayHold(negN)) continue;
          // The solid rule 1 first: it rejects most candidates at the first sign, cheaper than the
          // region's lookups (2CylinderEngine: the other order spent 30 % of the stage there);
          // the surface rule must see both sides of the face to reject, so the region goes first.
          if (doCull && !rule1Keeps(X, fd, Y, v)) continue;
          if (!doCull && unreached(v)) continue;
          if (surfaceCull && !surfaceRule1Keeps(fd, Y, v)) continue;
          if (doCull && unreached(v)) continue;
          if (xIsB)
            keep(out, {{f[0], f[1], f[2]}, {v, v, v}, 0});
          else
            keep(out, {{v, v, v}, {f[0], f[1], f[2]}, 0});
        }
      }
    });
  };
  const std::vector<ScanChunk> faceB = faceVertex(B, A, true);
  const std::vector<ScanChunk> faceA = faceVertex(A, B, false);
  // edge(B) ⊕ edge(−A): parallelogram b0−a0, b1−a0, b1−a1, b0−a1 as two closed triangles. With
  // culling, rule 2 can only pass where B's normal arc meets the negated arc of A's edge (for
  // surfaces: where the unoriented wedges meet).
  // Edges of B whose (solid or surface) arc can meet edge ia's: through its cells' buckets.
  auto edgeCandidates = [&](std::size_t ia, std::vector<std::uint32_t>& cand, std::vector<std::uint32_t>& stamp,
                            std::uint32_t& epoch, auto&& chunkReached, std::uint64_t& pruned) {
    cand.clear();
    const Cap& ca = doCull ? A.edgeCap[ia] : A.surfaceEdgeCap[ia];
    if (!cull || !buckets || ca.radius >= kWholeSphere) {
      for (std::uint32_t ib = 0; ib < B.edges.size(); ++ib) cand.push_back(ib);
      return;
    }
    if (stamp.empty()) stamp.assign(B.edges.size(), 0);
    ++epoch;
    auto take = [&](std::uint32_t ib) {
      if (stamp[ib] != epoch) stamp[ib] = epoch, cand.push_back(ib);
    };
    const GaussBuckets& mine = doCull ? A.edgeBuckets : A.surfaceEdgeBuckets;
    const GaussBuckets& theirs = doCull ? B.edgeBuckets : B.surfaceEdgeBuckets;
    const auto id = static_cast<std::uint32_t>(ia);
    auto takeList = [&](int list) {
      theirs.forChunks(list, chunkReached, [&](const std::uint32_t* b, const std::uint32_t* e, bool kept) {
        if (!kept) {
          pruned += static_cast<std::uint64_t>(e - b);
          return;
        }
        for (const std::uint32_t* it = b; it != e; ++it) take(*it);
      });
    };
    for (const std::uint32_t* c = mine.cellsOfBegin(id); c != mine.cellsOfEnd(id); ++c)
      // −A's arc is A's negated; the surface caps hold their antipodes already
      takeList(doCull ? GaussBuckets::antipode(static_cast<int>(*c)) : static_cast<int>(*c));
    takeList(GaussBuckets::kAlways);
  };
  const std::vector<ScanChunk> edges =
      scanInChunks(A.edges.size(), allowance, keptSoFar, [&](std::size_t begin, std::size_t end, ScanChunk& out) {
        std::vector<std::uint32_t> cand, stamp;
        std::uint32_t epoch = 0;
        double aLo[3], aHi[3], bLo[3], bHi[3];
        for (std::size_t ia = begin; ia < end; ++ia) {
          const TopoEdge& ea = A.edges[ia];
          if (doCull && ea.reflex) continue;  // rule 3
          if (region) {
            boxOf(A, {ea.v0, ea.v1}, aLo, aHi);
            if (!reachable(boxB, boxB + 3, aLo, aHi)) continue;
          }
          auto chunkReached = [&](const double* box) { return !region || reachable(box, box + 3, aLo, aHi); };
          edgeCandidates(ia, cand, stamp, epoch, chunkReached, out.stats.prunedQuads);
          out.stats.testedQuads += cand.size();
          // The arcs' caps (solid: −A's against B's; surfaces: the unoriented wedges) first, one
          // dot product, then the region's lookups, then rule 2.
          const CapReach& capA = doCull ? A.edgeReach[ia] : A.surfaceEdgeReach[ia];
          const std::vector<CapReach>& capsB = doCull ? B.edgeReach : B.surfaceEdgeReach;
          for (std::uint32_t ib : cand) {
            const TopoEdge& eb = B.edges[ib];
            if (doCull && eb.reflex) continue;  // rule 3
            if (cull && buckets && capsApart(capA, capsB[ib])) continue;  // arcs (wedges) cannot meet
            if (region) {
              boxOf(B, {eb.v0, eb.v1}, bLo, bHi);
              if (!reachable(bLo, bHi, aLo, aHi)) {
                ++out.stats.prunedQuads;
                continue;
              }
            }
            if (doCull) {
              if (!edgeEdgeMayContribute(A.vertex(ea.v0), A.vertex(ea.v1), A.vertex(ea.w0), A.vertex(ea.w1),
                                         B.vertex(eb.v0), B.vertex(eb.v1), B.vertex(eb.w0), B.vertex(eb.w1)))
                continue;  // rule 2
            } else if (surfaceCull) {
              if (!edgeEdgeMayContributeFast(A.vertex(ea.v0), A.vertex(ea.v1), A.vertex(ea.w0), A.vertex(ea.w1),
                                             B.vertex(eb.v0), B.vertex(eb.v1), B.vertex(eb.w0), B.vertex(eb.w1)))
                continue;  // rule 2 holds for surfaces too (it never uses the orientation)
            }
            ++out.quads;
            keep(out, {{eb.v0, eb.v1, eb.v1}, {ea.v0, ea.v0, ea.v1}, 0});
            keep(out, {{eb.v0, eb.v1, eb.v0}, {ea.v0, ea.v1, ea.v1}, 0});
          }
        }
      });
  // In scan order, as a serial scan would have kept them.
  std::size_t total = 0;
  for (const auto* part : {&faceB, &faceA, &edges})
    for (const ScanChunk& c : *part) total += c.prims.size();
  cs.prims_.reserve(total);
  std::uint64_t keptTriangles = 0, keptQuads = 0;
  for (const auto* part : {&faceB, &faceA, &edges})
    for (const ScanChunk& c : *part) {
      cs.prims_.insert(cs.prims_.end(), c.prims.begin(), c.prims.end());
      st.testedTriangles += c.stats.testedTriangles;
      st.testedQuads += c.stats.testedQuads;
      st.prunedTriangles += c.stats.prunedTriangles;
      st.prunedQuads += c.stats.prunedQuads;
      if (part != &edges) keptTriangles += c.kept;
      keptQuads += c.quads;
    }
  st.keptTriangles = keptTriangles;
  st.keptQuads = keptQuads;

  double scale = 0;
  for (double x : A.xyz) scale = std::max(scale, std::abs(x));
  for (double x : B.xyz) scale = std::max(scale, std::abs(x));
  cs.scale_ = scale;
  cs.buildBvh();
  if (stats) *stats += st;
  return cs;
}


// Primitives in Morton order of their box centres, halved recursively; node boxes bottom-up. One
// sort instead of a median partition per level: C-space objects of CAD parts with big planar faces
// hold millions of coplanar contact primitives, where the per-level partitions dominated the whole
// stage (2CylinderEngine: 56 % of the blocking time, the beam assembly 85 %). Every query is
// order-independent, so the tree's shape changes only the work.
void CSpaceObject::buildBvh() {
  nodes_.clear();
  const std::size_t n = prims_.size();
  if (n == 0) return;
  std::vector<double> box(6 * n);  // lo[3], hi[3] per primitive
  double clo[3], chi[3];
  for (int c = 0; c < 3; ++c) {
    clo[c] = std::numeric_limits<double>::infinity();
    chi[c] = -clo[c];
  }
  for (std::size_t k = 0; k < n; ++k) {
    const CPrim& q = prims_[k];
    for (int c = 0; c < 3; ++c) {
      double l = std::numeric_limits<double>::infinity(), h = -l;
      for (int i = 0; i < 3; ++i) {
        const double v = b_->vertex(q.b[i])[c] - a_->vertex(q.a[i])[c];
        l = std::min(l, v);
        h = std::max(h, v);
      }
      box[6 * k + c] = l;
      box[6 * k + 3 + c] = h;
      clo[c] = std::min(clo[c], l + h);  // twice the centre
      chi[c] = std::max(chi[c], l + h);
    }
  }
  std::vector<std::pair<std::uint64_t, std::uint32_t>> order(n);
  for (std::size_t k = 0; k < n; ++k) {
    double t[3];
    for (int c = 0; c < 3; ++c) {
      const double span = chi[c] - clo[c];
      t[c] = span > 0 ? (box[6 * k + c] + box[6 * k + 3 + c] - clo[c]) / span : 0.0;
    }
    order[k] = {mortonCode(t), static_cast<std::uint32_t>(k)};
  }
  std::sort(order.begin(), order.end());
  // Top-down ranges (children always get larger indices than their parent) ...
  struct Job {
    int node, first, count;
  };
  // Ranges over 4 split in two halves of at least 2, so there are at most n/2 leaves and n nodes
  // (n/2 was too few: the vector grew, ~2 % of the stage on the synthetic engine).
  nodes_.reserve(n);
  nodes_.push_back({});
  std::vector<Job> stack{{0, 0, static_cast<int>(n)}};
  while (!stack.empty()) {
    const Job j = stack.back();
    stack.pop_back();
    BvhNode& nd = nodes_[j.node];
    if (j.count <= 4) {
      nd.first = j.first;
      nd.count = j.count;
      continue;
    }
    const int mid = j.first + j.count / 2;
    const int left = static_cast<int>(nodes_.size());
    nodes_[j.node].left = left;
    nodes_[j.node].right = left + 1;
    nodes_.push_back({});
    nodes_.push_back({});
    stack.push_back({left, j.first, mid - j.first});
    stack.push_back({left + 1, mid, j.first + j.count - mid});
  }
  // ... then boxes from the last node back to the root.
  for (std::size_t i = nodes_.size(); i-- > 0;) {
    BvhNode& nd = nodes_[i];
    for (int c = 0; c < 3; ++c) {
      nd.lo[c] = std::numeric_limits<double>::infinity();
      nd.hi[c] = -nd.lo[c];
    }
    if (nd.count > 0) {
      for (int k = nd.first; k < nd.first + nd.count; ++k) {
        const double* x = &box[6 * static_cast<std::size_t>(order[static_cast<std::size_t>(k)].second)];
        for (int c = 0; c < 3; ++c) {
          nd.lo[c] = std::min(nd.lo[c], x[c]);
          nd.hi[c] = std::max(nd.hi[c], x[3 + c]);
        }
      }
    } else {
      for (const int child : {nd.left, nd.right})
        for (int c = 0; c < 3; ++c) {
          nd.lo[c] = std::min(nd.lo[c], nodes_[static_cast<std::size_t>(child)].lo[c]);
          nd.hi[c] = std::max(nd.hi[c], nodes_[static_cast<std::size_t>(child)].hi[c]);
        }
    }
  }
  std::vector<CPrim> sorted(n);
  for (std::size_t k = 0; k < n; ++k) sorted[k] = prims_[order[k].second];
  prims_.swap(sorted);
}

ObstacleView CSpaceObject::view() const {
  ObstacleView v;
  v.nodes = nodes_.empty() ? nullptr : nodes_.data();
  v.prims = prims_.data();
  v.xyzA = a_ ? a_->xyz.data() : nullptr;
  v.xyzB = b_ ? b_->xyz.data() : nullptr;
  v.scale = scale_;
  return v;
}

bool CSpaceObject::anyHit(const RayOrigin& r, const double* d) const {
  return anyHitWalk<ExactTests>(view(), r, d) == 1;
}

int CSpaceObject::firstBlockedStop(const double* o, const double* p, double delta, int lastStop) const {
  return firstBlockedStopWalk<ExactTests>(view(), o, p, delta, lastStop);
}

}  // namespace dismantle::cspace
