#include "engine/preprocess/shrink.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/geometry/bvh.h"
#include "engine/geometry/crack_repair.h"
#include "engine/geometry/mesh_topology.h"
#include "engine/geometry/point_in_solid.h"
#include "engine/geometry/tri_tri_intersect.h"
#include "engine/geometry/triangle_distance.h"
#include "engine/preprocess/safety_radius.h"
#include "engine/preprocess/stages.h"

namespace dismantle {
namespace {

// Runs body(i) for i in [0, n) on TBB; every block first polls cancellation, and the caller
// throws Cancelled afterwards (exceptions are not thrown across TBB's workers).
template <class Body>
void parallelFor(std::size_t n, TaskContext& ctx, Body&& body) {
  std::atomic<bool> stop{false};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const tbb::blocked_range<std::size_t>& r) {
    if (stop.load(std::memory_order_relaxed)) return;
    if (ctx.cancelled()) {
      stop.store(true, std::memory_order_relaxed);
      return;
    }
    for (std::size_t i = r.begin(); i != r.end(); ++i) body(i);
  });
  if (stop.load()) throw Cancelled();
}

std::string describeDefects(const MeshTopology& t) {
  std::string s;
  const auto add = [&](std::size_t n, const char* what) {
    if (n == 0) return;
    if (!s.empty()) s += ", ";
    s += std::to_string(n) + " " + what;
  };
  add(t.boundaryEdges, "boundary edge(s)");
  add(t.nonManifoldEdges, "non-manifold edge(s)");
  add(t.misorientedEdges, "misoriented edge(s)");
  add(t.degenerateTriangles, "degenerate triangle(s)");
  add(t.bowtieVertices, "bow-tie vertex/vertices");
  return s;
}

class Shrinker {
 public:
  Shrinker(const Mesh& welded, const MeshTopology& topo, double maxDistance, SafetyRadiusKernel& radii,
           TaskContext& ctx)
      : orig_(welded), topo_(topo), radii_(radii), ctx_(ctx) {
    const std::size_t nv = orig_.vertices.size();
    hair_ = 1e-9 * orig_.bbox().diagonal();
    orientation_ = signedVolume6(orig_) < 0 ? -1.0 : 1.0;
    if (topo_.closedManifold()) inside_.emplace(orig_);
    pos_ = orig_.vertices;
    left_.assign(nv, maxDistance);
    for (std::size_t v = 0; v < nv; ++v)
      if (topo_.irregular[v] || topo_.star(static_cast<std::uint32_t>(v)).empty()) left_[v] = 0;
    cur_.triangles = orig_.triangles;
    flatTriangles_.reserve(3 * orig_.triangles.size());
    for (const Tri& t : orig_.triangles) flatTriangles_.insert(flatTriangles_.end(), t.begin(), t.end());
  }

  // One round; returns the number of vertices that moved.
  std::size_t round(ShrinkReport& rep) {
    const std::size_t nv = pos_.size(), nt = orig_.triangles.size();
    cur_.vertices = pos_;
    // Unit outward face normals of the current mesh.
    faceNormal_.resize(nt);
    for (std::size_t f = 0; f < nt; ++f) faceNormal_[f] = orientation_ * cross(f, pos_);
    oldCross_ = faceNormal_;
    for (Vec3& n : faceNormal_) n = n.squaredNorm() > 0 ? n.normalized() : Vec3::Zero();

    // Angle-weighted outward vertex normals (§3.3.4); a vertex whose inward direction is not
    // below every incident face plane does not move this round.
    normal_.assign(nv, Vec3::Zero());
    parallelFor(nv, ctx_, [&](std::size_t v) { normal_[v] = vertexNormal(static_cast<std::uint32_t>(v)); });

    // Safety radius per face (§4.1.3.1), needed only up to twice the travel its vertices have left.
    computeFaceRadii();

    // Tentative steps: half the vertex's safety radius, capped by the remaining travel. Two faces
    // at distance d whose vertices all move d/2 towards each other would touch, so each step is
    // a hair (1e-9 of the diagonal, far above rounding) shorter than half the radius.
    step_.assign(nv, 0.0);
    next_ = pos_;
    parallelFor(nv, ctx_, [&](std::size_t v) {
      if (left_[v] <= 0 || normal_[v].squaredNorm() == 0) return;
      double r = std::numeric_limits<double>::infinity();
      for (std::uint32_t f : topo_.star(static_cast<std::uint32_t>(v))) r = std::min(r, faceRadius_[f]);
      const double s = std::min(0.5 * r - hair_, left_[v]);
      if (s > 0) {
        step_[v] = s;
        next_[v] = pos_[v] - s * normal_[v];
      }
    });
    std::size_t undone = 0;
    if (inside_) {
      // Every shrunk vertex must lie inside the original solid (SPEC §3.2).
      std::vector<std::uint8_t> outside(nv, 0);
      parallelFor(nv, ctx_, [&](std::size_t v) {
        if (step_[v] > 0 && !inside_->inside(next_[v])) outside[v] = 1;
      });
      for (std::size_t v = 0; v < nv; ++v)
        if (outside[v]) revert(v), ++undone;
    }
    // Undo moves that fold a vertex star, until none does (each pass undoes at least one move).
    for (;;) {
      std::vector<std::atomic<std::uint8_t>> bad(nv);
      for (auto& b : bad) b.store(0, std::memory_order_relaxed);
      parallelFor(nt, ctx_, [&](std::size_t f) { checkFace(f, bad); });
      parallelFor(nv, ctx_, [&](std::size_t u) { checkStar(static_cast<std::uint32_t>(u), bad); });
      std::size_t n = 0;
      for (std::size_t v = 0; v < nv; ++v)
        if (bad[v].load(std::memory_order_relaxed) && step_[v] > 0) revert(v), ++n;
      undone += n;
      if (n == 0) break;
    }
    rep.revertedMoves += undone;
    std::size_t moved = 0;
    for (std::size_t v = 0; v < nv; ++v) {
      if (step_[v] <= 0) continue;
      ++moved;
      pos_[v] = next_[v];
      left_[v] = std::max(0.0, left_[v] - step_[v]);
    }
    return moved;
  }

  const std::vector<Vec3>& positions() const { return pos_; }

 private:
  Vec3 cross(std::size_t f, const std::vector<Vec3>& p) const {
    const Tri& t = orig_.triangles[f];
    return (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]);
  }

  Vec3 vertexNormal(std::uint32_t v) const {
    if (left_[v] <= 0) return Vec3::Zero();
    Vec3 sum = Vec3::Zero();
    for (std::uint32_t f : topo_.star(v)) {
      const Tri& t = orig_.triangles[f];
      const int k = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
      const Vec3 e1 = pos_[t[(k + 1) % 3]] - pos_[v], e2 = pos_[t[(k + 2) % 3]] - pos_[v];
      const double angle = std::atan2(e1.cross(e2).norm(), e1.dot(e2));
      sum += angle * faceNormal_[f];
    }
    if (!(sum.squaredNorm() > 0)) return Vec3::Zero();
    const Vec3 n = sum.normalized();
    for (std::uint32_t f : topo_.star(v))
      if (!(n.dot(faceNormal_[f]) > 1e-6)) return Vec3::Zero();
    return n;
  }

  // The round's mesh flattened for the backend's kernel (safety_radius_impl.h), then its radii.
  void computeFaceRadii() {
    const std::size_t nv = pos_.size(), nt = orig_.triangles.size();
    std::vector<Aabb> boxes(nt);
    for (std::size_t f = 0; f < nt; ++f) boxes[f] = triangleBox(cur_, f);
    const Bvh bvh(boxes);
    std::vector<double> flatPos(3 * nv), flatBoxes(6 * nt);
    for (std::size_t v = 0; v < nv; ++v)
      for (int k = 0; k < 3; ++k) flatPos[3 * v + k] = pos_[v][k];
    for (std::size_t f = 0; f < nt; ++f)
      for (int k = 0; k < 3; ++k) {
        flatBoxes[6 * f + k] = boxes[f].lo[k];
        flatBoxes[6 * f + 3 + k] = boxes[f].hi[k];
      }
    std::vector<FlatBvhNode> nodes(bvh.nodes().size());
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const Bvh::Node& n = bvh.nodes()[i];
      for (int k = 0; k < 3; ++k) {
        nodes[i].lo[k] = n.box.lo[k];
        nodes[i].hi[k] = n.box.hi[k];
      }
      nodes[i].first = n.first;
      nodes[i].count = n.count;
    }
    SafetyRadiusView view;
    view.positions = flatPos.data();
    view.left = left_.data();
    view.triangles = flatTriangles_.data();
    view.boxes = flatBoxes.data();
    view.nodes = nodes.data();
    view.order = bvh.order().data();
    view.vertexCount = nv;
    view.faceCount = nt;
    view.nodeCount = nodes.size();
    view.hair = hair_;
    faceRadius_.assign(nt, 0.0);
    if (nt > 0) radii_.radii(view, faceRadius_.data(), ctx_);
  }

  void revert(std::size_t v) {
    step_[v] = 0;
    next_[v] = pos_[v];
  }

  bool touchesMove(const Tri& t) const { return step_[t[0]] > 0 || step_[t[1]] > 0 || step_[t[2]] > 0; }

  void blame(const Tri& t, std::vector<std::atomic<std::uint8_t>>& bad) const {
    for (std::uint32_t k : t)
      if (step_[k] > 0) bad[k].store(1, std::memory_order_relaxed);
  }

  // A face must not flip or collapse.
  void checkFace(std::size_t f, std::vector<std::atomic<std::uint8_t>>& bad) const {
    const Tri& t = orig_.triangles[f];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || !touchesMove(t)) return;
    const Vec3 c = orientation_ * cross(f, next_);
    if (!(c.dot(oldCross_[f]) > 0)) blame(t, bad);
  }

  // Two faces of u's star that share only u must not meet anywhere else.
  void checkStar(std::uint32_t u, std::vector<std::atomic<std::uint8_t>>& bad) const {
    const auto st = topo_.star(u);
    for (std::size_t i = 0; i < st.size(); ++i) {
      const Tri& a = orig_.triangles[st[i]];
      for (std::size_t j = i + 1; j < st.size(); ++j) {
        const Tri& b = orig_.triangles[st[j]];
        if (!touchesMove(a) && !touchesMove(b)) continue;
        int shared = 0;
        for (std::uint32_t x : a)
          for (std::uint32_t y : b) shared += x == y;
        if (shared != 1) continue;
        const int ka = a[0] == u ? 0 : (a[1] == u ? 1 : 2), kb = b[0] == u ? 0 : (b[1] == u ? 1 : 2);
        if (starPairIntersects(next_[u], next_[a[(ka + 1) % 3]], next_[a[(ka + 2) % 3]], next_[b[(kb + 1) % 3]],
                               next_[b[(kb + 2) % 3]])) {
          blame(a, bad);
          blame(b, bad);
        }
      }
    }
  }

  const Mesh& orig_;
  const MeshTopology& topo_;
  SafetyRadiusKernel& radii_;
  TaskContext& ctx_;
  std::vector<std::uint32_t> flatTriangles_;
  double orientation_ = 1.0;
  double hair_ = 0.0;
  std::optional<SolidInsideTest> inside_;
  Mesh cur_;
  std::vector<Vec3> pos_, next_, normal_, faceNormal_, oldCross_;
  std::vector<double> left_, step_, faceRadius_;
};

}  // namespace

Mesh shrinkMesh(const Mesh& mesh, double maxDistance, int iterations, TaskContext& ctx, ShrinkReport* report,
                double progressBase, double progressSpan, SafetyRadiusKernel* radii) {
  ShrinkReport local;
  ShrinkReport& rep = report ? *report : local;
  rep = {};
  if (!(maxDistance > 0) || iterations <= 0 || mesh.triangles.empty()) return mesh;
  std::vector<std::uint32_t> weldMap;
  const Mesh welded = weldIdenticalVertices(mesh, &weldMap);
  const MeshTopology topo = buildTopology(welded);
  rep.closedManifold = topo.closedManifold();
  if (!rep.closedManifold) rep.problem = describeDefects(topo);
  for (std::uint8_t irr : topo.irregular) rep.fixedVertices += irr;
  if (topo.misorientedEdges > 0) {
    rep.problem += "; inward normals are undefined, not shrunk";
    return mesh;
  }
  if (!rep.closedManifold) rep.problem += "; irregular vertices kept fixed, no inside check";

  Shrinker shrinker(welded, topo, maxDistance, radii ? *radii : cpuSafetyRadii(), ctx);
  for (int it = 0; it < iterations; ++it) {
    ctx.throwIfCancelled();
    ctx.progress(progressBase + progressSpan * it / iterations, "shrinking");
    if (shrinker.round(rep) == 0) break;
    ++rep.iterationsWithMoves;
  }
  Mesh out = mesh;
  const auto& p = shrinker.positions();
  for (std::size_t i = 0; i < out.vertices.size(); ++i) {
    out.vertices[i] = p[weldMap[i]];
    rep.maxDisplacement = std::max(rep.maxDisplacement, (out.vertices[i] - mesh.vertices[i]).norm());
  }
  return out;
}

namespace {

// The stage's progress over groups shrunk at once: each group's fraction weighted by its
// share of the triangles, reported under one lock.
class StageProgress {
 public:
  StageProgress(const Assembly& as, TaskContext& ctx) : ctx_(ctx), share_(as.groups.size()), done_(as.groups.size()) {
    double total = 0;
    for (const PartGroup& g : as.groups) total += static_cast<double>(g.shape.triangleCount());
    for (std::size_t k = 0; k < share_.size(); ++k)
      share_[k] = total > 0 ? static_cast<double>(as.groups[k].shape.triangleCount()) / total : 0.0;
  }
  void set(std::size_t group, double fraction) {
    const std::lock_guard lock(mutex_);
    sum_ += share_[group] * (fraction - done_[group]);
    done_[group] = fraction;
    ctx_.progress(std::clamp(sum_, 0.0, 1.0), "shrinking");
  }

 private:
  TaskContext& ctx_;
  std::vector<double> share_, done_;
  double sum_ = 0;
  std::mutex mutex_;
};

// One group's view of the shrinking stage's context: cancellation is the stage's; warnings are
// kept so the stage logs them in group order; progress goes to the stage's sum.
class GroupContext : public TaskContext {
 public:
  GroupContext(const TaskContext& stage, StageProgress& progress, std::size_t group)
      : stage_(stage), progress_(progress), group_(group) {}
  void progress(double fraction, std::string_view) override { progress_.set(group_, fraction); }
  bool cancelled() const override { return stage_.cancelled(); }
  void warn(std::string message) override { warnings.push_back(std::move(message)); }
  std::vector<std::string> warnings;

 private:
  const TaskContext& stage_;
  StageProgress& progress_;
  std::size_t group_;
};

// Group g's representative with its cracks closed and shrunk (SPEC §3.2).
Mesh shrinkGroup(const Assembly& as, const PartGroup& g, const PreprocessParams& params, SafetyRadiusKernel& radii,
                 TaskContext& ctx) {
  const std::string who = "part group " + std::to_string(g.index) + " ('" +
                          (g.members.empty() ? std::string("?") : as.parts[g.members.front()].name) + "')";
  const double diagonal = g.shape.bbox().diagonal();
  // Close the tessellation's cracks first: a closed representative is shrunk everywhere (not
  // only at regular vertices) and gets the solid culling rules in the C-space stage.
  CrackRepairReport crack;
  Mesh shape = closeCracks(g.shape, params.crackTolerance * diagonal, &crack);
  if (crack.applied)
    ctx.warn(who + ": closed cracks (" + std::to_string(crack.weldedVertices) + " boundary vertices welded, " +
             std::to_string(crack.splitEdges) + " T-junction edges split, " + std::to_string(crack.filledHoles) +
             " one-triangle holes filled, within " + std::to_string(params.crackTolerance) +
             " of the diagonal): boundary edges " + std::to_string(crack.boundaryEdgesBefore) + " -> " +
             std::to_string(crack.boundaryEdgesAfter));
  // τ/2 per part (SPEC §3.2): two parts that are free shrunk then overlap by at most about τ.
  const double cap = std::min(params.sigma * diagonal, 0.5 * params.toleranceFor(as.diameter));
  if (!(cap > 0) || params.lambda <= 0) return shape;
  ShrinkReport rep;
  Mesh out = shrinkMesh(shape, cap, params.lambda, ctx, &rep, 0.0, 1.0, &radii);
  if (!rep.problem.empty()) ctx.warn(who + ": mesh has " + rep.problem);
  return out;
}

}  // namespace

// Groups are shrunk in parallel, each with its own parallel rounds: a model's many small groups
// left most cores idle when they ran one after another (2CylinderEngine: 6 s on 16 threads, the
// largest stage once blocking ran on the GPU). Each group's result depends on its mesh alone.
std::vector<Mesh> shrinkShapes(const Assembly& as, const PreprocessParams& params, TaskContext& ctx,
                               SafetyRadiusKernel& radii) {
  const std::size_t n = as.groups.size();
  std::vector<Mesh> out(n);
  std::vector<std::vector<std::string>> warnings(n);
  StageProgress progress(as, ctx);
  std::atomic<bool> stop{false};
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t k) {
    if (stop.load() || ctx.cancelled()) {
      stop = true;
      return;
    }
    GroupContext group(ctx, progress, k);
    try {
      out[k] = shrinkGroup(as, as.groups[k], params, radii, group);
    } catch (const Cancelled&) {
      stop = true;
      return;
    }
    warnings[k] = std::move(group.warnings);
    progress.set(k, 1.0);
  });
  if (stop.load()) throw Cancelled();
  for (std::vector<std::string>& w : warnings)
    for (std::string& m : w) ctx.warn(std::move(m));
  ctx.progress(1.0, "shrinking");
  return out;
}

std::vector<Mesh> shrinkShapes(const Assembly& as, const PreprocessParams& params, TaskContext& ctx) {
  return shrinkShapes(as, params, ctx, cpuSafetyRadii());
}

namespace {

class CpuSafetyRadii final : public SafetyRadiusKernel {
 public:
  void radii(const SafetyRadiusView& view, double* radius, TaskContext& ctx) override {
    parallelFor(view.faceCount, ctx,
                [&](std::size_t f) { radius[f] = faceSafetyRadius(view, static_cast<std::uint32_t>(f)); });
  }
};

}  // namespace

SafetyRadiusKernel& cpuSafetyRadii() {
  static CpuSafetyRadii kernel;
  return kernel;
}

}  // namespace dismantle
