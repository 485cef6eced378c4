// The Gauss-map buckets' cell lists (gauss_map.h): each cap is in exactly the cells the definition
// names, angleBetween(axis, centre) <= cap radius + cell radius + kCapMargin (and their
// antipodes when symmetric). build() decides most cells by a dot product instead of the acos;
// here every cap's cells are compared with the acos of every (cap, cell) pair, on random caps and
// on caps aimed at cell centres and cell corners, from a point up to kWholeSphere.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <set>

#include "engine/preprocess/cspace/gauss_map.h"

using namespace dismantle::cspace;

namespace {

std::set<std::uint32_t> cellsByAcos(const Cap& cap) {
  std::set<std::uint32_t> cells;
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
    cap.radius = k % 3 == 0 ? radii[k % 9] : 1.49 * unit(rng) * unit(rng);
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
  std::vector<double> boxes(6 * caps.size(), 0.0);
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
  MESSAGE(caps.size() << " caps, " << listed << " (cap, cell) entries, all as the acos definition");
  CHECK(listed > caps.size());
}
