// Part groups (§3.3.3, §4.1.2): parts whose local meshes are identical and whose R are equal
// within 1e-6 differ only by translation. Unlike the thesis (which trusted names), identity is
// decided from geometry: meshes are centred at their vertex centroid, hashed on quantised
// coordinates and then compared vertex by vertex.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <unordered_map>

#include "engine/assembly/assembly.h"
#include "engine/assembly/subassemblies.h"
#include "engine/core/error.h"

namespace dismantle {
namespace {

constexpr double kRotationTolerance = 1e-6;
constexpr double kVertexTolerance = 1e-6;     // relative to the mesh's bounding-box diagonal
constexpr double kMaxVertexTolerance = 1e-3;  // likewise

bool nearlyIdentity(const Mat3& R) { return (R - Mat3::Identity()).cwiseAbs().maxCoeff() <= 1e-9; }

// Drops triangles with repeated indices or exactly zero area; returns how many were dropped.
std::size_t dropDegenerate(Mesh& m) {
  std::size_t before = m.triangles.size();
  std::erase_if(m.triangles, [&](const Tri& t) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return true;
    const Vec3 n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
    return n.squaredNorm() == 0.0;
  });
  return before - m.triangles.size();
}

// Identity tolerance, per coordinate: what the file's stored precision allows (a float or 6-digit
// copy baked far from the origin carries errors proportional to |coordinate|), but at least 1e-6
// and at most 1e-3 of the mesh's diagonal, so grouping never moves geometry by more than 0.1% of
// a part (well under the default contact threshold D = 0.001·L).
double identityTolerance(double diagonal, double storedError) {
  return std::clamp(storedError, kVertexTolerance * diagonal, kMaxVertexTolerance * diagonal);
}

// The hash bucket of a mesh uses only what tolerance cannot change: vertex and triangle counts
// and the triangle indices. Geometry enters through a coarse logarithmic size class; candidates
// are looked up in the neighbouring classes too, so two meshes equal within tolerance always
// meet, however close to a class boundary they are.
std::size_t topologyHash(const Mesh& m) {
  std::size_t h = std::hash<std::size_t>{}(m.vertices.size() * 1000003u + m.triangles.size());
  auto mix = [&](std::size_t v) { h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2); };
  for (const Tri& t : m.triangles)
    for (auto k : t) mix(k);
  return h;
}

long long sizeClass(double diagonal) {
  return static_cast<long long>(std::floor(std::log(std::max(diagonal, 1e-300)) / std::log(1.01)));
}

bool sameMesh(const Mesh& a, const Mesh& b, double tol) {
  if (a.vertices.size() != b.vertices.size() || a.triangles != b.triangles) return false;
  for (std::size_t i = 0; i < a.vertices.size(); ++i)
    if ((a.vertices[i] - b.vertices[i]).cwiseAbs().maxCoeff() > tol) return false;
  return true;
}

// Area-weighted principal component axes of the surface, sorted by decreasing variance; each
// axis's largest component is made positive so the result is deterministic.
Mat3 surfacePrincipalAxes(const Mesh& m) {
  double area = 0;
  Vec3 mean = Vec3::Zero();
  for (const Tri& t : m.triangles) {
    const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    const double w = 0.5 * (b - a).cross(c - a).norm();
    area += w;
    mean += w * (a + b + c) / 3.0;
  }
  if (area <= 0) return Mat3::Identity();
  mean /= area;
  Mat3 cov = Mat3::Zero();
  for (const Tri& t : m.triangles) {
    const Vec3 a = m.vertices[t[0]] - mean, b = m.vertices[t[1]] - mean, c = m.vertices[t[2]] - mean;
    const double w = 0.5 * (b - a).cross(c - a).norm();
    // Exact second moment of a triangle: (w/12) * (sum of outer products + (a+b+c)(a+b+c)^T).
    const Vec3 s = a + b + c;
    cov += (w / 12.0) * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  Eigen::SelfAdjointEigenSolver<Mat3> solver(cov);
  Mat3 axes;
  for (int k = 0; k < 3; ++k) {
    Vec3 v = solver.eigenvectors().col(2 - k).normalized();
    int big = 0;
    v.cwiseAbs().maxCoeff(&big);
    if (v[big] < 0) v = -v;
    // Snap components that are numerically zero, so axis-aligned parts give exact world axes.
    for (int a = 0; a < 3; ++a)
      if (std::abs(v[a]) < 1e-12) v[a] = 0;
    axes.col(k) = v.normalized();
  }
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  return axes;
}

Mat3 fileAxes(const Mat3& R) {
  // Orthonormal frame closest to R's columns (Gram-Schmidt keeps the first axis exact).
  Mat3 q;
  q.col(0) = R.col(0).normalized();
  q.col(1) = (R.col(1) - R.col(1).dot(q.col(0)) * q.col(0)).normalized();
  q.col(2) = q.col(0).cross(q.col(1));
  return q;
}

}  // namespace

Assembly buildAssembly(std::vector<RawPart> raw, const std::string& file, const std::string& format) {
  Assembly as;
  as.file = file;
  as.format = format;

  std::map<std::string, int> nameCount;
  std::unordered_multimap<std::size_t, int> meshByHash;  // topology hash -> mesh index
  std::vector<double> meshDiagonal, meshStoredError;     // per distinct mesh
  std::vector<long long> meshClass;
  std::vector<std::vector<int>> groupsOfMesh;
  std::vector<std::string> degenerate;  // "name (k)" per part that lost triangles
  std::size_t degenerateTotal = 0;
  std::vector<std::vector<RawAssemblyNode>> chains;  // per kept part: its enclosing named nodes
  for (std::size_t i = 0; i < raw.size(); ++i) {
    RawPart& rp = raw[i];
    if (std::string problem = rp.mesh.validate(); !problem.empty())
      throw InputError(file, "part '" + rp.name + "': " + problem);
    if (!rp.R.allFinite() || !rp.t.allFinite())
      throw InputError(file, "part '" + rp.name + "': placement has a non-finite entry");
    if (std::size_t dropped = dropDegenerate(rp.mesh)) {
      degenerate.push_back("'" + rp.name + "' (" + std::to_string(dropped) + ")");
      degenerateTotal += dropped;
    }
    if (rp.mesh.triangles.empty()) {
      as.warnings.push_back("part '" + rp.name + "': no triangles, skipped");
      continue;
    }
    const double scale = rp.R.cwiseAbs().maxCoeff();
    if (!(std::abs(rp.R.determinant()) > 1e-12 * scale * scale * scale)) {
      as.warnings.push_back("part '" + rp.name + "': singular transform, skipped");
      continue;
    }
    // The error the file's precision allows scales with the stored coordinates' magnitude.
    double magnitude = 0;
    for (const Vec3& v : rp.mesh.vertices) magnitude = std::max(magnitude, v.cwiseAbs().maxCoeff());
    const double storedError = std::max(rp.precision, 0.0) * magnitude;
    // Centre the local mesh at its vertex centroid; move the difference into the placement.
    Vec3 c = Vec3::Zero();
    for (const Vec3& v : rp.mesh.vertices) c += v;
    c /= static_cast<double>(rp.mesh.vertices.size());
    for (Vec3& v : rp.mesh.vertices) v -= c;
    const Vec3 offset = rp.t + rp.R * c;
    const double diagonal = rp.mesh.bbox().diagonal();
    // Finite coordinates can still be too large to compute with (near ±1e308 sums and extents
    // overflow): refused, before a size class or a tolerance is made of an infinite size.
    if (!c.allFinite() || !offset.allFinite() || !std::isfinite(diagonal))
      throw InputError(file, "part '" + rp.name + "': coordinates too large (its size overflows)");

    // Distinct mesh: same topology bucket, neighbouring size class, equal within tolerance.
    const std::size_t h = topologyHash(rp.mesh);
    const long long cls = sizeClass(diagonal);
    int meshIndex = -1;
    for (auto [it, end] = meshByHash.equal_range(h); it != end && meshIndex < 0; ++it) {
      const int m = it->second;
      if (std::abs(meshClass[m] - cls) > 1) continue;
      const double tol = identityTolerance(std::min(diagonal, meshDiagonal[m]), storedError + meshStoredError[m]);
      if (sameMesh(as.meshes[m], rp.mesh, tol)) meshIndex = m;
    }
    if (meshIndex < 0) {
      meshIndex = static_cast<int>(as.meshes.size());
      as.meshes.push_back(std::move(rp.mesh));
      meshByHash.emplace(h, meshIndex);
      meshDiagonal.push_back(diagonal);
      meshStoredError.push_back(storedError);
      meshClass.push_back(cls);
      groupsOfMesh.emplace_back();
    }
    // Group: same mesh and same R within tolerance.
    int groupIndex = -1;
    for (int gi : groupsOfMesh[meshIndex])
      if ((as.groups[gi].R - rp.R).cwiseAbs().maxCoeff() <= kRotationTolerance) {
        groupIndex = gi;
        break;
      }
    if (groupIndex < 0) {
      PartGroup g;
      g.index = groupIndex = static_cast<int>(as.groups.size());
      g.mesh = meshIndex;
      g.R = rp.R;
      as.groups.push_back(std::move(g));
      groupsOfMesh[meshIndex].push_back(groupIndex);
    }
    Part p;
    p.index = static_cast<int>(as.parts.size());
    std::string base = rp.name.empty() ? "part" + std::to_string(p.index) : rp.name;
    int& seen = nameCount[base];
    p.name = seen == 0 ? base : base + "#" + std::to_string(seen + 1);
    ++seen;
    p.group = groupIndex;
    p.offset = offset;
    p.fileRotation = rp.R;
    p.fileTranslation = rp.t;
    as.groups[groupIndex].members.push_back(p.index);
    as.parts.push_back(std::move(p));
    chains.push_back(std::move(rp.enclosing));
  }
  if (!degenerate.empty()) {
    // One line, however many parts: CAD exports often carry slivers in every part.
    std::string list;
    for (std::size_t k = 0; k < degenerate.size() && k < 5; ++k) list += (k ? ", " : "") + degenerate[k];
    if (degenerate.size() > 5) list += ", ...";
    as.warnings.push_back("dropped " + std::to_string(degenerateTotal) + " degenerate triangle(s) in " +
                          std::to_string(degenerate.size()) + " part(s): " + list);
  }
  if (as.parts.empty()) throw InputError(file, "no part with triangles found");
  // A generated "#k" name could collide with a real name in the file; repeat until unique.
  for (bool changed = true; changed;) {
    changed = false;
    std::map<std::string, int> seen;
    for (Part& p : as.parts)
      if (seen[p.name]++ > 0) {
        p.name += "#" + std::to_string(seen[p.name]);
        changed = true;
      }
  }
  as.subassemblies = buildSubassemblies(chains, as.warnings);
  for (PartGroup& g : as.groups) {
    g.shape = as.meshes[g.mesh].transformed(g.R, Vec3::Zero());
    g.box = g.shape.bbox();
    g.axesFromFile = !nearlyIdentity(g.R);
    g.principalAxes = g.axesFromFile ? fileAxes(g.R) : surfacePrincipalAxes(g.shape);
  }
  for (const Part& p : as.parts) as.bbox.extend(as.partBox(p.index));
  as.diameter = as.bbox.diagonal();
  if (!std::isfinite(as.diameter)) throw InputError(file, "coordinates too large (the model's size overflows)");
  return as;
}

std::size_t Assembly::triangleCount() const {
  std::size_t n = 0;
  for (const Part& p : parts) n += groups[p.group].shape.triangleCount();
  return n;
}

Mesh Assembly::worldMesh(int part) const { return shapeOf(part).translated(parts[part].offset); }

Aabb Assembly::partBox(int part) const { return groups[parts[part].group].box.translated(parts[part].offset); }

std::optional<int> Assembly::findPart(const std::string& name) const {
  for (const Part& p : parts)
    if (p.name == name) return p.index;
  return std::nullopt;
}

}  // namespace dismantle
