// The BVH answers overlap queries and pair traversals exactly like brute force over all boxes.
#include <doctest/doctest.h>

#include <random>
#include <set>

#include "engine/geometry/bvh.h"
#include "engine/geometry/triangle_distance.h"

using namespace dismantle;

namespace {
std::vector<Aabb> randomBoxes(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> pos(-10, 10), size(0, 2);
  std::vector<Aabb> boxes(n);
  for (Aabb& b : boxes) {
    b.lo = Vec3(pos(rng), pos(rng), pos(rng));
    b.hi = b.lo + Vec3(size(rng), size(rng), size(rng));
    if (rng() % 7 == 0) b.hi = b.lo;  // degenerate (a point)
  }
  return boxes;
}
}  // namespace

TEST_CASE("bvh overlap query equals brute force") {
  std::mt19937 rng(10);
  for (int n : {1, 2, 5, 100, 1000}) {
    const auto boxes = randomBoxes(rng, n);
    const Bvh bvh(boxes);
    for (int q = 0; q < 50; ++q) {
      const Aabb query = randomBoxes(rng, 1)[0];
      std::set<std::uint32_t> expected, got;
      for (int i = 0; i < n; ++i)
        if (boxDistanceSq(boxes[i], query) <= 1.0) expected.insert(i);
      bvh.traverse([&](const Aabb& b) { return boxDistanceSq(b, query) <= 1.0; },
                   [&](std::uint32_t i) {
                     if (boxDistanceSq(boxes[i], query) <= 1.0) got.insert(i);
                     return true;
                   });
      CHECK(got == expected);
    }
  }
}

TEST_CASE("bvh pair traversal equals brute force, and stops when asked") {
  std::mt19937 rng(11);
  const auto a = randomBoxes(rng, 300), b = randomBoxes(rng, 200);
  const Bvh ta(a), tb(b);
  std::set<std::pair<std::uint32_t, std::uint32_t>> expected, got;
  for (std::uint32_t i = 0; i < a.size(); ++i)
    for (std::uint32_t j = 0; j < b.size(); ++j)
      if (a[i].overlaps(b[j])) expected.insert({i, j});
  CHECK(traversePairs(ta, tb, [](const Aabb& x, const Aabb& y) { return x.overlaps(y); },
                      [&](std::uint32_t i, std::uint32_t j) {
                        if (a[i].overlaps(b[j])) got.insert({i, j});
                        return true;
                      }));
  CHECK(got == expected);
  CHECK(!expected.empty());
  int visits = 0;
  CHECK_FALSE(traversePairs(ta, tb, [](const Aabb& x, const Aabb& y) { return x.overlaps(y); },
                            [&](std::uint32_t i, std::uint32_t j) { return !(a[i].overlaps(b[j]) && ++visits == 3); }));
  CHECK(visits == 3);
}

TEST_CASE("bvh of identical boxes stays a valid tree") {
  std::vector<Aabb> same(1000, Aabb{Vec3(0, 0, 0), Vec3(1, 1, 1)});
  const Bvh bvh(same);
  int count = 0;
  bvh.traverse([](const Aabb&) { return true; }, [&](std::uint32_t) { return ++count, true; });
  CHECK(count == 1000);
}

TEST_CASE("bvh nearest-first minimum equals brute force and prunes") {
  std::mt19937 rng(12);
  for (int n : {1, 3, 50, 2000}) {
    const auto boxes = randomBoxes(rng, n);
    const Bvh bvh(boxes);
    for (int q = 0; q < 30; ++q) {
      const Vec3 p = Vec3(rng() % 200 / 10.0 - 10, rng() % 200 / 10.0 - 10, rng() % 200 / 10.0 - 10);
      const Aabb query{p, p};
      double expected = 50.0 * 50.0;  // the starting bound, as a caller would pass a reach
      for (const Aabb& b : boxes) expected = std::min(expected, boxDistanceSq(b, query));
      double bound = 50.0 * 50.0;
      int visits = 0;
      bvh.nearestFirst([&](const Aabb& b) { return boxDistanceSq(b, query); },
                       [&](std::uint32_t i) {
                         ++visits;
                         bound = std::min(bound, boxDistanceSq(boxes[i], query));
                       },
                       bound);
      CHECK(bound == expected);
      if (n == 2000) CHECK(visits < 200);
    }
  }
}
