// A parametric synthetic "engine" for benchmarks (SPEC §7 scales: 512 parts / ~0.5M triangles
// like the thesis's Aviation Engine, up to 10,000 parts / 10M triangles). A fixed crankcase plate
// carries a grid of identical cylinder units; each unit is
//   block (square tube with a round bore) ─ piston in the bore ─ two valves whose discs sit in
//   the bore under the head ─ head plate ─ four head bolts,
// nine parts, all copies placed by translation so the whole engine has only 7 distinct meshes
// (crankcase, block, piston, head, valve, bolt, dowel). Dowel pins on a front row make up the
// exact part count. Tessellation: `segments` sides per round feature.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "samples/builders/cell_solid.h"
#include "samples/builders/primitives.h"
#include "samples/builders/samples.h"

namespace dismantle::samples {
namespace {

constexpr double kPitch = 80;  // unit spacing in x and y (blocks are 70 wide: 10 mm gaps)

struct Layout {
  int units = 0, fillers = 0, cols = 1, rows = 1;
};

Layout layoutFor(int parts) {
  if (parts < 10 || parts > 100000) throw std::invalid_argument("synthetic engine: parts must be in 10..100000");
  Layout l;
  l.units = (parts - 1) / 9;
  l.fillers = (parts - 1) % 9;
  l.cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(l.units))));
  l.rows = (l.units + l.cols - 1) / l.cols;
  return l;
}

struct UnitMeshes {
  Mesh crankcase, block, piston, head, valve, bolt, dowel;
};

UnitMeshes unitMeshes(const Layout& l, int n, int levels) {
  if (n < 24 || n % 24 != 0) throw std::invalid_argument("synthetic engine: segments must be a positive multiple of 24");
  UnitMeshes m;
  const double xMax = std::max(l.cols * kPitch, 160.0) - 40;
  m.crankcase = box(Vec3(-40, -80, -20), Vec3(xMax, l.rows * kPitch - 40, 0));
  const double pi = 3.14159265358979323846;
  m.block = sweepRings({polygonRing(4, 35, pi / 4, 0, n), polygonRing(4, 35, pi / 4, 80, n), circleRing(25, 80, n),
                        circleRing(25, 0, n)},
                       true);
  if (levels < 1 || levels > 10000) throw std::invalid_argument("synthetic engine: piston levels must be in 1..10000");
  std::vector<Ring> piston;
  for (int k = 0; k <= levels; ++k) piston.push_back(circleRing(25, snap(40.0 * k / levels), n));
  m.piston = sweepRings(piston, false);
  m.head = plateWithHoles(Vec3(-35, -35, 80), Vec3(35, 35, 95),
                          {{-12, 0, 3}, {12, 0, 3}, {-27, -27, 4}, {27, -27, 4}, {-27, 27, 4}, {27, 27, 4}}, 6, n);
  m.valve = sweepRings({circleRing(10, 56, n), circleRing(10, 60, n), circleRing(3, 60, n), circleRing(3, 100, n)}, false);
  // Hex head on top (z 95..100), shank through the head plate down to the block (z 80..95).
  m.bolt = rotatedSnapped(hexBolt(10, 5, 4, 0, 20, n), rotationAbout(Vec3(1, 0, 0), pi));
  for (Vec3& v : m.bolt.vertices) v.z() += 100;
  m.dowel = cylinder(5, 0, 30, n);
  return m;
}

}  // namespace

std::vector<RawPart> syntheticEngineParts(const SyntheticEngineParams& params) {
  const Layout l = layoutFor(params.parts);
  const UnitMeshes m = unitMeshes(l, params.segments, params.pistonLevels);
  std::vector<RawPart> parts;
  parts.reserve(static_cast<std::size_t>(params.parts));
  parts.push_back({"crankcase", m.crankcase, Mat3::Identity(), Vec3::Zero()});
  for (int u = 0; u < l.units; ++u) {
    const Vec3 c((u % l.cols) * kPitch, (u / l.cols) * kPitch, 0);
    const std::string id = std::to_string(u + 1);
    auto add = [&](const std::string& name, const Mesh& mesh, const Vec3& at) {
      parts.push_back({name + "_" + id, mesh, Mat3::Identity(), c + at});
    };
    add("block", m.block, Vec3::Zero());
    add("piston", m.piston, Vec3::Zero());
    add("intake_valve", m.valve, Vec3(-12, 0, 0));
    add("exhaust_valve", m.valve, Vec3(12, 0, 0));
    add("head", m.head, Vec3::Zero());
    for (int b = 0; b < 4; ++b)
      parts.push_back({"head_bolt_" + id + "_" + std::to_string(b + 1), m.bolt, Mat3::Identity(),
                       c + Vec3(b % 2 ? 27 : -27, b / 2 ? 27 : -27, 0)});
  }
  for (int f = 0; f < l.fillers; ++f)
    parts.push_back({"dowel_" + std::to_string(f + 1), m.dowel, Mat3::Identity(), Vec3(-30 + 20 * f, -60, 0)});
  return parts;
}

std::size_t syntheticEngineTriangles(const SyntheticEngineParams& params) {
  const Layout l = layoutFor(params.parts);
  const UnitMeshes m = unitMeshes(l, params.segments, params.pistonLevels);
  const std::size_t unit = m.block.triangleCount() + m.piston.triangleCount() + m.head.triangleCount() +
                           2 * m.valve.triangleCount() + 4 * m.bolt.triangleCount();
  return m.crankcase.triangleCount() + static_cast<std::size_t>(l.units) * unit +
         static_cast<std::size_t>(l.fillers) * m.dowel.triangleCount();
}

int syntheticEngineSegmentsFor(int parts, std::size_t targetTriangles) {
  int best = 24;
  double bestErr = -1;
  for (int n = 24; n <= 24 * 64; n += 24) {
    const double t = static_cast<double>(syntheticEngineTriangles({parts, n, 1}));
    const double err = std::abs(t - static_cast<double>(targetTriangles));
    if (bestErr < 0 || err < bestErr) best = n, bestErr = err;
    if (t > static_cast<double>(targetTriangles)) break;  // counts grow with n
  }
  return best;
}

SyntheticEngineParams syntheticEngineParamsFor(int parts, std::size_t targetTriangles) {
  const double target = static_cast<double>(targetTriangles);
  SyntheticEngineParams p{parts, 24, 1};
  // Coarse: the largest segment count that stays within the budget ...
  for (int n = 48; n <= 24 * 64; n += 24) {
    if (static_cast<double>(syntheticEngineTriangles({parts, n, 1})) > target) break;
    p.segments = n;
  }
  // ... fine: each extra piston level adds 2 * segments triangles per unit.
  const Layout l = layoutFor(parts);
  const double base = static_cast<double>(syntheticEngineTriangles(p));
  if (l.units > 0 && target > base)
    p.pistonLevels = 1 + static_cast<int>(std::lround((target - base) / (2.0 * p.segments * l.units)));
  p.pistonLevels = std::min(p.pistonLevels, 10000);
  return p;
}

}  // namespace dismantle::samples
