// The Gauss-map buckets' cell lists (gauss_map.h): each cap is in exactly the cells the definition
// names, angleBetween(axis, centre) <= cap radius + cell radius + kCapMargin (and their
// antipodes when symmetric). build() decides most cells by a dot product instead of the acos;
// here every cap's cells are compared with the acos of every (cap, cell) pair, on random caps and
// on caps aimed at cell centres and cell corners, from a point up to kWholeSphere (and wider: the
// "always" list); and every list's order (the Morton order of the items' box centres).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "engine/geometry/morton.h"

#include "engine/preprocess/cspace/gauss_map.h"

using namespace dismantle::cspace;

namespace {

std::set<std::uint32_t> cellsByAcos(const Cap& cap) {
  std::set<std::uint32_t> cells;
  if (cap.radius >= kWholeSphere) return cells;  // in the "always" list, no cell's
  for (int c = 0; c < GaussBuckets::kCells; ++c)
    if (angleBetween(cap.axis, GaussBuckets::cellCentre(c)) <= cap.radius + GaussBuckets::cellRadius(c) + kCapMargin) {
      cells.insert(static_cast<std::uint32_t>(c));
      if (cap.symmetric) cells.insert(static_cast<std::uint32_t>(GaussBuckets::antipode(c)));
    }
  return cells;
}

void setAxis(Cap& cap, double x, double y, double z) {
  const double len = std::sqrt(x * x + y * y + z * z);
  cap.axis[0] = x / len, cap.axis[1] = y / len, cap.axis[2] = z / len;
}

}  // namespace

TEST_CASE("Gauss buckets list each cap in the cells the acos definition names") {
  std::mt19937_64 rng(71);
  std::normal_distribution<double> nd;
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<Cap> caps;
  const double radii[] = {0.0, 1e-9, 1e-4, 0.01, 0.05, 0.2, 0.7, 1.2, 1.49};
  for (int k = 0; k < 3000; ++k) {
    Cap cap;
    setAxis(cap, nd(rng), nd(rng), nd(rng));
    cap.radius = k % 3 == 0 ? radii[k % 9] : (k % 50 == 1 ? 1.6 : 1.49 * unit(rng) * unit(rng));
    cap.symmetric = k % 4 == 0;
    caps.push_back(cap);
  }
  // Aimed at cell centres and at a cell's corner directions (cube-face grid points), where cells
  // meet and a cap's reach ends near cell borders.
  for (int c = 0; c < GaussBuckets::kCells; c += 7) {
    Cap cap;
    const double* centre = GaussBuckets::cellCentre(c);
    setAxis(cap, centre[0], centre[1], centre[2]);
    cap.radius = radii[c % 9];
    caps.push_back(cap);
  }
  for (int i = 0; i <= GaussBuckets::kG; ++i)
    for (int j = 0; j <= GaussBuckets::kG; ++j) {
      Cap cap;
      setAxis(cap, 1.0, -1 + 2.0 * i / GaussBuckets::kG, -1 + 2.0 * j / GaussBuckets::kG);
      cap.radius = radii[(i + j) % 9];
      caps.push_back(cap);
    }
  // Random item boxes: each list must be in the Morton order of the box centres, then by index.
  std::vector<double> boxes(6 * caps.size());
  for (std::size_t i = 0; i < caps.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const double a = unit(rng), b = unit(rng) * 0.1;
      boxes[6 * i + c] = a;
      boxes[6 * i + 3 + c] = a + b;
    }
  GaussBuckets buckets;
  buckets.build(caps, std::vector<bool>(caps.size(), true), boxes);
  std::size_t listed = 0;
  for (std::uint32_t i = 0; i < caps.size(); ++i) {
    const std::set<std::uint32_t> got(buckets.cellsOfBegin(i), buckets.cellsOfEnd(i));
    CAPTURE(i);
    CAPTURE(caps[i].radius);
    REQUIRE(got == cellsByAcos(caps[i]));
    listed += got.size();
  }
  // Every list (the cells', then the too-wide caps') holds its items once, in (code, index) order.
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (std::size_t i = 0; i < caps.size(); ++i)
    for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], boxes[6 * i + c]), hi[c] = std::max(hi[c], boxes[6 * i + 3 + c]);
  std::vector<std::uint64_t> code(caps.size());
  for (std::size_t i = 0; i < caps.size(); ++i) {
    double t[3];
    for (int c = 0; c < 3; ++c) t[c] = (0.5 * (boxes[6 * i + c] + boxes[6 * i + 3 + c]) - lo[c]) / (hi[c] - lo[c]);
    code[i] = dismantle::mortonCode(t);
  }
  for (int l = 0; l <= GaussBuckets::kAlways; ++l) {
    std::vector<std::uint32_t> expected, got;
    for (std::uint32_t i = 0; i < caps.size(); ++i) {
      const bool in = l == GaussBuckets::kAlways ? caps[i].radius >= kWholeSphere
                                                 : std::count(buckets.cellsOfBegin(i), buckets.cellsOfEnd(i), l) > 0;
      if (in) expected.push_back(i);
    }
    std::sort(expected.begin(), expected.end(),
              [&](std::uint32_t x, std::uint32_t y) { return code[x] != code[y] ? code[x] < code[y] : x < y; });
    buckets.forChunks(l, [](const double*) { return true; },
                      [&](const std::uint32_t* b, const std::uint32_t* e, bool) { got.insert(got.end(), b, e); });
    CAPTURE(l);
    REQUIRE(got == expected);
  }
  MESSAGE(caps.size() << " caps, " << listed << " (cap, cell) entries, all as the acos definition");
  CHECK(listed > caps.size());
}
