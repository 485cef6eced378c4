#include "engine/preprocess/cspace/surface_gauss.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>

#include "engine/geometry/predicates_impl.h"

namespace dismantle::cspace {
namespace {

// An unoriented bounding cap (the set and its antipode).
Cap capOf(const std::vector<const double*>& pts) {
  Cap c = boundingCap(pts);
  c.symmetric = true;
  return c;
}

Cap wholeSphere() {
  Cap c;
  c.radius = kWholeSphere;
  c.symmetric = true;
  return c;
}

// The unoriented wedge of a two-faced edge (surface_gauss.h).
Cap edgeWedge(const MeshTopology& t, const TopoEdge& e) {
  if (e.w0 == e.w1) return wholeSphere();  // one face (or more than two): B's side never straddles
  const double* v0 = t.vertex(e.v0);
  const double* v1 = t.vertex(e.v1);
  const double* w0 = t.vertex(e.w0);
  const double* w1 = t.vertex(e.w1);
  double n0[3], n1[3];
  if (!unitCross(v0, v1, w0, n0) || !unitCross(v0, v1, w1, n1)) return wholeSphere();
  const int s = pred::diffDet3Sign(v0, v1, v0, w0, v0, w1);  // n0raw · (w1 − v0)
  if (s == 0) {
    // coplanar faces: on opposite sides of the edge (a flat edge) only c = ±n keeps both signs
    // from straddling; folded onto each other (n0, n1 parallel, same way) every c does. The raw
    // normals are exactly (anti)parallel here, so a clear rounded dot tells the two apart.
    const double d = n0[0] * n1[0] + n0[1] * n1[1] + n0[2] * n1[2];
    return d < -0.5 ? capOf({n0}) : wholeSphere();
  }
  // orient each normal so the other face lies behind it: the wedge runs from n0 to n1
  for (int k = 0; k < 3; ++k) {
    n0[k] *= -s;
    n1[k] *= s;
  }
  return capOf({n0, n1});
}

// Cap of K ∪ −K for vertex v from its closed fan (surface_gauss.h); whole sphere where that is
// not shown.
Cap fanCone(const MeshTopology& t, std::uint32_t v, const std::vector<std::uint32_t>& faces) {
  const std::uint32_t deg = t.nbrStart[v + 1] - t.nbrStart[v];
  if (faces.empty() || faces.size() != deg) return wholeSphere();
  // the fan: face (v, a, b) in its own cyclic order gives a -> b; one closed, consistently
  // oriented fan iff every neighbour has one successor and following them is a single cycle
  std::vector<std::uint32_t> from, to;
  for (std::uint32_t f : faces) {
    const Tri& tri = t.triangles[f];
    int k = -1, hits = 0;
    for (int i = 0; i < 3; ++i)
      if (tri[i] == v) k = i, ++hits;
    if (hits != 1) return wholeSphere();
    from.push_back(tri[(k + 1) % 3]);
    to.push_back(tri[(k + 2) % 3]);
  }
  auto successor = [&](std::uint32_t a) -> int {
    int found = -1;
    for (std::size_t i = 0; i < from.size(); ++i)
      if (from[i] == a) {
        if (found >= 0) return -2;
        found = static_cast<int>(i);
      }
    return found;
  };
  std::uint32_t at = from[0];
  for (std::uint32_t step = 0; step < deg; ++step) {
    const int i = successor(at);
    if (i < 0 || (step + 1 < deg && to[static_cast<std::size_t>(i)] == from[0])) return wholeSphere();
    at = to[static_cast<std::size_t>(i)];
  }
  if (at != from[0]) return wholeSphere();
  // every face plane must support the star, all from the same side of the fan's orientation
  bool pos = false, neg = false;
  std::vector<double> normals(3 * faces.size());
  for (std::size_t g = 0; g < faces.size(); ++g) {
    const double* a = t.vertex(from[g]);
    const double* b = t.vertex(to[g]);
    if (!unitCross(t.vertex(v), a, b, &normals[3 * g])) return wholeSphere();
    for (std::uint32_t k = t.nbrStart[v]; k < t.nbrStart[v + 1] && !(pos && neg); ++k) {
      const int s = pred::diffDet3Sign(t.vertex(v), a, t.vertex(v), b, t.vertex(v), t.vertex(t.nbr[k]));
      pos = pos || s > 0;
      neg = neg || s < 0;
    }
    if (pos && neg) return wholeSphere();  // a saddle or a reflex fold: not bounded here
  }
  std::vector<const double*> pts;
  if (!pos && !neg) {
    // flat star: K = ±n if the fan goes round the plane (all normals the same way), else wider
    for (std::size_t g = 1; g < faces.size(); ++g) {
      const double* n = &normals[3 * g];
      if (n[0] * normals[0] + n[1] * normals[1] + n[2] * normals[2] < 0.5) return wholeSphere();
    }
    pts.push_back(normals.data());
    return capOf(pts);
  }
  if (neg)
    for (double& x : normals) x = -x;  // oriented towards the star: m_g · (y_i − v) >= 0
  for (std::size_t g = 0; g < faces.size(); ++g) pts.push_back(&normals[3 * g]);
  return capOf(pts);
}

// A bound on K ∪ −K from the neighbour directions alone, for any star (saddles, rims, bumpy
// near-flat fans): take a plane normal m (the least-spread direction of the unit edges) and write
// each unit edge as p_i + z_i·m. If the in-plane directions p_i leave no angular gap of g or more,
// every in-plane unit u has some i with u·p̂_i <= −cos(g/2); then n = q + c·m in K gives
// 0 <= q·p_i + c·z_i <= −cos(g/2)|q||p_i| + |c||z_i|, so |q|/|c| <= τ/cos(g/2) with
// τ = max |z_i|/|p_i|: n is within atan(τ/cos(g/2)) of ±m. Any m gives a valid bound; rounding
// of τ and g is covered by inflating both.
Cap neighbourCone(const MeshTopology& t, std::uint32_t v) {
  const std::uint32_t b = t.nbrStart[v], e = t.nbrStart[v + 1];
  if (e - b < 3) return wholeSphere();
  std::vector<Eigen::Vector3d> dirs;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  const Eigen::Map<const Eigen::Vector3d> y(t.vertex(v));
  for (std::uint32_t k = b; k < e; ++k) {
    const Eigen::Vector3d d = Eigen::Map<const Eigen::Vector3d>(t.vertex(t.nbr[k])) - y;
    if (!(d.norm() > 0)) return wholeSphere();
    dirs.push_back(d.normalized());
    scatter += dirs.back() * dirs.back().transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
  const Eigen::Vector3d m = eig.eigenvectors().col(0).normalized();
  const Eigen::Vector3d u1 = m.unitOrthogonal(), u2 = m.cross(u1);
  double tau = 0;
  std::vector<double> angle;
  for (const Eigen::Vector3d& d : dirs) {
    const double z = d.dot(m);
    const Eigen::Vector3d p = d - z * m;
    const double len = p.norm();
    if (!(len > 1e-6)) return wholeSphere();
    tau = std::max(tau, std::abs(z) / len);
    angle.push_back(std::atan2(p.dot(u2), p.dot(u1)));
  }
  std::sort(angle.begin(), angle.end());
  double gap = angle.front() + 2 * std::numbers::pi - angle.back();
  for (std::size_t i = 1; i < angle.size(); ++i) gap = std::max(gap, angle[i] - angle[i - 1]);
  gap += 1e-9;
  tau = tau * (1 + 1e-9) + 1e-12;
  if (gap >= std::numbers::pi - 1e-3) return wholeSphere();
  Cap c;
  c.symmetric = true;
  for (int k = 0; k < 3; ++k) c.axis[k] = m[k];
  c.radius = std::min(kWholeSphere, std::atan(tau / std::cos(gap / 2)) + kCapMargin);
  return c;
}

// K = {n : n·e_k >= 0} (e_k = y_k − y over v's neighbours) from its extreme rays. A pointed
// polyhedral cone is the conic hull of its extreme rays, and each lies on two of the planes
// n·e_i = 0: ±(e_i × e_j) satisfying every constraint. Any subset of the constraints bounds a
// superset of K, so neighbour directions within 1e-6 rad of one kept (up to sign) are dropped,
// which leaves only well-conditioned pairs: every cross product's direction is then known within
// `err`, which loosens the feasibility test and widens the cap. No feasible ray: K = {0} (rule 1
// never passes: every plane through v has neighbours strictly on both sides, so the solid and
// the surface rule 1 drop v against every face; saddles of fillets and blends are such vertices).
// Rays spread wider than kWholeSphere, or K holding a line: the whole sphere. Non-convex
// vertices where a flat face meets a concave wall (a hole's rim, a pocket's floor) have a tiny K
// but neither a convex fan nor a plane their neighbours hug, so fanCone and neighbourCone give up
// there (2CylinderEngine: most of its "always" candidates, issue 11).
Cap dualCone(const MeshTopology& t, std::uint32_t v) {
  const std::uint32_t b = t.nbrStart[v], n = t.nbrStart[v + 1] - b;
  if (n < 3 || n > 16) return wholeSphere();
  const double* y = t.vertex(v);
  struct Dir {
    Eigen::Vector3d u;  // unit e_k
    double err;         // bound on the angle between u and the exact direction
  };
  std::vector<Dir> dirs;
  for (std::uint32_t k = b; k < b + n; ++k) {
    const double* q = t.vertex(t.nbr[k]);
    const Eigen::Vector3d e(q[0] - y[0], q[1] - y[1], q[2] - y[2]);
    const double len = e.norm();
    double mag = 0;
    for (int c = 0; c < 3; ++c) mag = std::max(mag, std::abs(q[c]) + std::abs(y[c]));
    if (!(len > 0)) return wholeSphere();
    const double err = 8 * pred::kEps * mag / len + 8 * pred::kEps;  // rounded differences, norm
    if (err > 1e-9) return wholeSphere();
    const Eigen::Vector3d u = e / len;
    bool redundant = false;
    for (const Dir& d : dirs) redundant = redundant || u.cross(d.u).norm() < 1e-6;
    if (!redundant) dirs.push_back({u, err});
  }
  if (dirs.size() < 2) return wholeSphere();  // one direction: K is a half-space, and no pair below
  std::vector<Eigen::Vector3d> rays;
  double worst = 0;
  for (std::size_t i = 0; i < dirs.size(); ++i)
    for (std::size_t j = i + 1; j < dirs.size(); ++j) {
      const Eigen::Vector3d c = dirs[i].u.cross(dirs[j].u);
      const double s = c.norm();  // >= sin(1e-6) by the pruning, less rounding
      // A unit vector's direction moves by at most its inputs' errors over the sine.
      const double err = (dirs[i].err + dirs[j].err + 8 * pred::kEps) / (s - 4 * pred::kEps) + 4 * pred::kEps;
      const Eigen::Vector3d r = c / s;
      for (const double sign : {1.0, -1.0}) {
        bool feasible = true;
        for (const Dir& d : dirs) feasible = feasible && sign * r.dot(d.u) >= -(err + d.err + 4 * pred::kEps);
        if (feasible) {
          rays.push_back(sign * r);
          worst = std::max(worst, err);
        }
      }
    }
  if (rays.empty()) {
    Cap none;
    none.none = true;
    return none;
  }
  std::vector<const double*> pts;
  for (const Eigen::Vector3d& r : rays) pts.push_back(r.data());
  Cap c = boundingCap(pts);  // a line in K (r and −r) gives a zero sum: the whole sphere
  if (c.radius >= kWholeSphere) return wholeSphere();
  c.radius = std::min(kWholeSphere, c.radius + worst);
  c.symmetric = true;  // K ∪ −K, as every cap here
  return c;
}

// The tightest of the bounds (none when K = {0}).
Cap vertexCone(const MeshTopology& t, std::uint32_t v, const std::vector<std::uint32_t>& faces) {
  const Cap dual = dualCone(t, v);
  if (dual.none) return dual;
  const Cap fan = fanCone(t, v, faces);
  const Cap any = neighbourCone(t, v);
  const Cap& tighter = fan.radius <= any.radius ? fan : any;
  return dual.radius < tighter.radius ? dual : tighter;
}

}  // namespace

std::vector<Cap> surfaceVertexCaps(const MeshTopology& t, const std::vector<std::vector<std::uint32_t>>& facesAt) {
  std::vector<Cap> caps(t.vertexCount());
  for (std::uint32_t v = 0; v < caps.size(); ++v) caps[v] = vertexCone(t, v, facesAt[v]);
  return caps;
}

void buildSurfaceGaussData(MeshTopology& t, const std::vector<Cap>& vertexCaps) {
  t.surfaceVertexBuckets.build(vertexCaps, std::vector<bool>(vertexCaps.size(), true), t.vertexBoxes());
  t.surfaceVertexReach.resize(vertexCaps.size());
  for (std::size_t v = 0; v < vertexCaps.size(); ++v) t.surfaceVertexReach[v] = CapReach::of(vertexCaps[v]);
  t.surfaceEdgeCap.resize(t.edges.size());
  for (std::size_t i = 0; i < t.edges.size(); ++i) t.surfaceEdgeCap[i] = edgeWedge(t, t.edges[i]);
  t.surfaceEdgeBuckets.build(t.surfaceEdgeCap, std::vector<bool>(t.edges.size(), true), t.edgeBoxes());
  t.surfaceEdgeReach.resize(t.edges.size());
  for (std::size_t i = 0; i < t.edges.size(); ++i) t.surfaceEdgeReach[i] = CapReach::of(t.surfaceEdgeCap[i]);
}

}  // namespace dismantle::cspace
