// Part groups from geometry identity (§3.3.3): the hashed lookup in buildAssembly against a
// brute-force oracle that compares every pair, on random small scenes; and the cases that broke
// quantised hashing (meshes equal within tolerance on either side of a rounding boundary).
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <random>

#include "engine/assembly/assembly.h"

using namespace dismantle;

namespace {

Mesh tetra(double a, double b, double c) {
  Mesh m;
  m.vertices = {Vec3(0, 0, 0), Vec3(a, 0, 0), Vec3(0, b, 0), Vec3(0, 0, c)};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

// Oracle: parts i and j share a group iff their centred local meshes agree vertex by vertex
// within 1e-6 of the diagonal (same triangles) and their R agree within 1e-6. First match wins,
// against the first member of each group, compared pairwise with no hashing at all.
std::vector<int> oracleGroups(const std::vector<RawPart>& raw) {
  auto centred = [](Mesh m) {
    Vec3 c = Vec3::Zero();
    for (const Vec3& v : m.vertices) c += v;
    c /= double(m.vertices.size());
    for (Vec3& v : m.vertices) v -= c;
    return m;
  };
  std::vector<int> group(raw.size(), -1), firstOfGroup;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const Mesh mi = centred(raw[i].mesh);
    for (std::size_t g = 0; g < firstOfGroup.size() && group[i] < 0; ++g) {
      const RawPart& r = raw[firstOfGroup[g]];
      const Mesh mr = centred(r.mesh);
      if (mr.triangles != mi.triangles || (r.R - raw[i].R).cwiseAbs().maxCoeff() > 1e-6) continue;
      const double tol = 1e-6 * std::min(mi.bbox().diagonal(), mr.bbox().diagonal());
      bool same = true;
      for (std::size_t k = 0; k < mi.vertices.size(); ++k) same = same && (mi.vertices[k] - mr.vertices[k]).cwiseAbs().maxCoeff() <= tol;
      if (same) group[i] = int(g);
    }
    if (group[i] < 0) {
      group[i] = int(firstOfGroup.size());
      firstOfGroup.push_back(int(i));
    }
  }
  return group;
}

}  // namespace

TEST_CASE("meshes equal within tolerance group even across a quantisation boundary") {
  // The old hash rounded coordinates to 1e-4 of the diagonal: values a hair either side of
  // (k + 1/2)·q rounded apart. Put vertices right there, then perturb by 1e-9 of the diagonal.
  const double diag = tetra(1, 1, 1).bbox().diagonal();
  const double q = diag * 1e-4;
  Mesh a = tetra(1, 1, 1);
  for (Vec3& v : a.vertices) v = (v / q).array().floor().matrix() * q + Vec3::Constant(0.5 * q);
  Mesh b = a;
  for (std::size_t k = 0; k < b.vertices.size(); ++k) b.vertices[k] += Vec3::Constant((k % 2 ? 1 : -1) * 1e-9 * diag);
  std::vector<RawPart> raw = {{"a", a, Mat3::Identity(), Vec3::Zero()}, {"b", b, Mat3::Identity(), Vec3(3, 0, 0)}};
  const Assembly as = buildAssembly(raw, "mem", "memory");
  CHECK(as.groups.size() == 1);
  CHECK(as.meshes.size() == 1);
  // Scaled by 1.0000001 (inside tolerance) and by 1.01 (outside): the size classes are 1% wide.
  raw.push_back({"c", a.transformed(Mat3::Identity() * 1.0000001, Vec3::Zero()), Mat3::Identity(), Vec3(6, 0, 0)});
  raw.push_back({"d", a.transformed(Mat3::Identity() * 1.01, Vec3::Zero()), Mat3::Identity(), Vec3(9, 0, 0)});
  const Assembly as2 = buildAssembly(raw, "mem", "memory");
  CHECK(as2.groups.size() == 2);
  CHECK(as2.parts[2].group == as2.parts[0].group);
  CHECK(as2.parts[3].group != as2.parts[0].group);
}

TEST_CASE("stored precision: 6-digit copies group, exact ones only within 1e-6") {
  Mesh a = tetra(20, 25, 30);
  Mesh b = a;
  b.vertices[1].x() += 4e-4;  // rounding of a 6-digit value near 100: 2e-5 of the diagonal
  std::vector<RawPart> raw = {{"a", a.translated(Vec3(100, 0, 0)), Mat3::Identity(), Vec3::Zero()},
                              {"b", b.translated(Vec3(150, 0, 0)), Mat3::Identity(), Vec3::Zero()}};
  CHECK(buildAssembly(raw, "mem", "memory").groups.size() == 2);  // exact input: different meshes
  raw[0].precision = raw[1].precision = 5e-6;                       // "printed with 6 digits"
  CHECK(buildAssembly(raw, "mem", "memory").groups.size() == 1);
  // Never more than 1e-3 of the diagonal, whatever the file claims.
  b.vertices[1].x() += 0.2;
  raw[1].mesh = b.translated(Vec3(150, 0, 0));
  raw[0].precision = raw[1].precision = 0.1;
  CHECK(buildAssembly(raw, "mem", "memory").groups.size() == 2);
}

TEST_CASE("random scenes: hashed grouping equals the brute-force oracle") {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int scene = 0; scene < 200; ++scene) {
    CAPTURE(scene);
    const std::vector<Mesh> bases = {tetra(1, 2, 3), tetra(1, 2, 3.001), tetra(3, 2, 1), tetra(0.01, 0.02, 0.03)};
    const std::vector<Mat3> rotations = {Mat3::Identity(), Eigen::AngleAxisd(0.5, Vec3::UnitZ()).toRotationMatrix(),
                                         Eigen::AngleAxisd(2.0, Vec3(1, 1, 1).normalized()).toRotationMatrix()};
    std::vector<RawPart> raw;
    const int n = 2 + int(rng() % 12);
    for (int i = 0; i < n; ++i) {
      RawPart p;
      p.name.assign(1, 'p');  // (not = "p": GCC 12 + ASan warns falsely, bug 105329)
      Mesh m = bases[rng() % bases.size()];
      const double diag = m.bbox().diagonal();
      // Noise far below or far above the 1e-6 tolerance, so the expected partition is unambiguous.
      const double noise = (rng() % 3 == 0) ? 1e-3 * diag : 1e-10 * diag;
      for (Vec3& v : m.vertices) v += noise * Vec3(u(rng), u(rng), u(rng));
      p.R = rotations[rng() % rotations.size()];
      if (rng() % 4 == 0) p.R += Mat3::Constant(rng() % 2 ? 1e-9 : 1e-4);  // inside / outside 1e-6
      const bool baked = rng() % 2;  // baked into world coordinates, or placed by (R, t)
      const Vec3 t(10 * u(rng), 10 * u(rng), 10 * u(rng));
      if (baked && p.R == rotations[0]) {
        p.mesh = m.translated(t);
      } else {
        p.mesh = m;
        p.t = t;
      }
      raw.push_back(std::move(p));
    }
    const std::vector<int> expected = oracleGroups(raw);
    const Assembly as = buildAssembly(raw, "mem", "memory");
    REQUIRE(as.parts.size() == raw.size());
    for (std::size_t i = 0; i < raw.size(); ++i)
      for (std::size_t j = 0; j < i; ++j) CHECK((as.parts[i].group == as.parts[j].group) == (expected[i] == expected[j]));
    // Every part's world geometry is its own (grouping moved nothing beyond tolerance).
    for (std::size_t i = 0; i < raw.size(); ++i) {
      const Mesh w = as.worldMesh(int(i));
      const Mesh truth = raw[i].mesh.transformed(raw[i].R, raw[i].t);
      for (std::size_t k = 0; k < w.vertices.size(); ++k) CHECK((w.vertices[k] - truth.vertices[k]).norm() <= 1e-4 * (1 + as.diameter));
    }
  }
}

TEST_CASE("10,000 parts of one mesh: one group, found without comparing every pair") {
  std::vector<RawPart> raw;
  for (int i = 0; i < 10000; ++i) raw.push_back({"bolt", tetra(1, 2, 3), Mat3::Identity(), Vec3(i * 4.0, 0, 0)});
  const Assembly as = buildAssembly(raw, "mem", "memory");
  CHECK(as.groups.size() == 1);
  CHECK(as.groups[0].members.size() == 10000);
  CHECK(as.parts[9999].name == "bolt#10000");
}
