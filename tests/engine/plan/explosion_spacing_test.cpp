// Explosion spacing beyond the thesis rule (issue 21 point 9, explosion.h): a partition keeps a
// gap from what it clears that grows with its own breadth, and stops at the first place that is
// clear; with a view, moved partitions that are not nested in one another are apart on screen
// (their projected boxes), which the thesis rule alone does not give: in the parallel projection,
// and with the view's spread in every perspective camera of its orientation that shows them all.
#include <doctest/doctest.h>

#include <array>
#include <limits>
#include <random>

#include "engine/core/error.h"
#include "engine/plan/explosion_screen.h"
#include "engine/plan/planner.h"
#include "explosion_util.h"
#include "scene_util.h"

using namespace dismantle;
using namespace dismantle::test;

namespace {

bool strictlyOverlap(const Aabb& a, const Aabb& b) {
  return (a.lo.array() < b.hi.array()).all() && (b.lo.array() < a.hi.array()).all();
}

Aabb grown(const Aabb& b, double g) { return {b.lo - Vec3::Constant(g), b.hi + Vec3::Constant(g)}; }

const SequenceStep& stepOf(const PlanResult& r, int x) {
  for (const SequenceStep& s : r.sequence)
    if (s.partition == x) return s;
  throw Error("no step for partition " + std::to_string(x));
}

// The box's 8 corners projected on the view's axes: x0, y0, x1, y1.
std::array<double, 4> projected(const Aabb& b, const ExplosionView& v) {
  const double inf = std::numeric_limits<double>::infinity();
  std::array<double, 4> r{inf, inf, -inf, -inf};
  for (int k = 0; k < 8; ++k) {
    const Vec3 c(k & 1 ? b.hi.x() : b.lo.x(), k & 2 ? b.hi.y() : b.lo.y(), k & 4 ? b.hi.z() : b.lo.z());
    r[0] = std::min(r[0], c.dot(v.right)), r[2] = std::max(r[2], c.dot(v.right));
    r[1] = std::min(r[1], c.dot(v.up)), r[3] = std::max(r[3], c.dot(v.up));
  }
  return r;
}

// Apart on screen by at least `gap` along x or y.
bool apartOnScreen(const std::array<double, 4>& a, const std::array<double, 4>& b, double gap) {
  return a[2] + gap <= b[0] || b[2] + gap <= a[0] || a[3] + gap <= b[1] || b[3] + gap <= a[1];
}

// Pairs of moved partitions, neither nested in the other, whose projected boxes are not apart by
// `gap`, and moved partitions drawn over their start (where they are drawn less their own offset:
// the start moves with the partitions holding it); `pairs` counts the pairs looked at.
int screenOverlaps(const Planner& p, const PlanResult& r, const ExplosionLayout& lay, const ExplosionView& v,
                   double gap, int& pairs) {
  int overlaps = 0;
  for (std::size_t i = 0; i < r.sequence.size(); ++i) {
    const int x = r.sequence[i].partition;
    const Aabb shown = shownBox(p, x, lay);
    overlaps += !apartOnScreen(projected(shown, v), projected(shown.translated(-lay.partitionOffset.at(x)), v), gap);
    for (std::size_t j = i + 1; j < r.sequence.size(); ++j) {
      const int y = r.sequence[j].partition;
      if (nestedIn(p, x, y) || nestedIn(p, y, x)) continue;
      ++pairs;
      overlaps += !apartOnScreen(projected(shown, v), projected(shownBox(p, y, lay), v), gap);
    }
  }
  return overlaps;
}

}  // namespace

TEST_CASE(
    "explosion gap: each partition stops clear of what it clears by its own breadth times ownSpacing, no further") {
  std::mt19937 rng(31);
  int laidOut = 0, ownWins = 0, checkedStops = 0;
  for (int it = 0; it < 40; ++it) {
    // Only root children required: no sequence partition is nested in another, so each is drawn
    // as its parts' boxes moved by its own offset.
    SyntheticScene s = randomSynthetic(12 + int(rng() % 20), rng, 1);
    Planner p(s.as, s.info);
    for (int k = 0; k < 3; ++k) {
      const int x = p.tree().leafOf(int(rng() % s.as.parts.size()));
      if (p.tree().node(x).parent == PartitionTree::kRoot) p.setRequired(x, true);
    }
    const PlanResult& r = p.plan();
    if (!r.solved) continue;
    ++laidOut;
    ExplosionParams params;
    params.spacing = 0.004;  // small, so the own-breadth gap decides for most partitions
    params.ownSpacing = 1.5;
    const ExplosionLayout lay = p.explosion(params);
    const double base = params.spacing * s.as.diameter;
    Aabb bb = s.as.bbox;
    for (const auto& layer : r.layers) {
      std::vector<int> order = layer;  // placed in removal order
      std::sort(order.begin(), order.end(), [&](int a, int b) {
        return std::make_pair(stepOf(r, a).phase, a) < std::make_pair(stepOf(r, b).phase, b);
      });
      std::vector<Aabb> placed;
      for (int x : order) {
        Aabb home;
        for (int q : p.tree().node(x).parts) home.extend(p.index().partBox(q));
        const auto path = stepOf(r, x).action.path(s.info.delta);
        REQUIRE_FALSE(path.empty());
        const Vec3 u = path.back().normalized();
        Vec3 legs = Vec3::Zero();
        for (std::size_t k = 0; k + 1 < path.size(); ++k) legs += path[k];
        // The breadth: the middle one of the box's three sizes.
        const Vec3 size = home.hi - home.lo;
        const double mid = std::max(std::min(size.x(), size.y()), std::min(std::max(size.x(), size.y()), size.z()));
        const double own = params.ownSpacing * mid;
        const double gap = std::max(base, own);
        ownWins += own > base;
        const Aabb moved = home.translated(lay.partitionOffset.at(x));
        const double slack = 1e-9 * s.as.diameter;
        CHECK_FALSE(strictlyOverlap(moved, grown(bb, gap - slack)));
        for (const Aabb& o : placed) CHECK_FALSE(strictlyOverlap(moved, grown(o, gap - slack)));
        // No further than needed: a little less travel along the last leg is not clear.
        const double travel = (lay.partitionOffset.at(x) - legs).dot(u);
        if (travel > 1e-6 * s.as.diameter) {
          ++checkedStops;
          const Aabb shy = home.translated(legs + (travel - 1e-6 * s.as.diameter) * u);
          bool blocked = strictlyOverlap(shy, grown(bb, gap));
          for (const Aabb& o : placed) blocked = blocked || strictlyOverlap(shy, grown(o, gap));
          CHECK_MESSAGE(blocked, "partition " << x << " travels further than it needs (it " << it << ")");
        }
        placed.push_back(moved);
      }
      for (const Aabb& o : placed) bb.extend(o);
    }
  }
  MESSAGE(laidOut << " layouts, " << ownWins << " partitions whose own-breadth gap is the larger, " << checkedStops
                  << " stops checked");
  CHECK(laidOut > 10);
  CHECK(ownWins > 50);
  CHECK(checkedStops > 50);
}

TEST_CASE("explosion for a view: moved partitions are apart on screen from their start and from one another") {
  std::mt19937 rng(77);
  const ExplosionView view = obliqueView();
  int layouts = 0, nestedLayouts = 0, pairs = 0, overlapsWithout = 0, overlapsBounded = 0, pairsBounded = 0;
  for (int it = 0; it < 300; ++it) {
    NestedProblem np(rng, 3);
    Planner& p = np.p;
    const PlanResult& r = p.plan();
    if (!r.solved || r.sequence.size() < 2) continue;
    ++layouts;
    for (const SequenceStep& st : r.sequence)
      nestedLayouts += p.tree().node(st.partition).parent != PartitionTree::kRoot;
    const double L = np.s.as.diameter;
    ExplosionParams params;
    params.view = view;
    params.screenTravel = 1e4;  // unbounded in effect: every pair can be got apart
    const ExplosionLayout lay = p.explosion(params);
    const double gap = params.screenSpacing * L * (1 - 1e-9);
    int n = 0;
    CHECK_MESSAGE(screenOverlaps(p, r, lay, view, gap, n) == 0, "it " << it);
    pairs += n;
    // The same problems without the view overlap on screen: the property is the screen rule's.
    int unused = 0;
    overlapsWithout += screenOverlaps(p, r, p.explosion(ExplosionParams{}), view, gap, unused);
    // With the default bound on the extra travel, fewer (and the 3D invariants still hold).
    ExplosionParams bounded;
    bounded.view = view;
    const ExplosionLayout b = p.explosion(bounded);
    overlapsBounded += screenOverlaps(p, r, b, view, gap, pairsBounded);
    for (std::size_t i = 0; i < r.sequence.size(); ++i)
      for (std::size_t j = i + 1; j < r.sequence.size(); ++j) {
        const int x = r.sequence[i].partition, y = r.sequence[j].partition;
        if (nestedIn(p, x, y) || nestedIn(p, y, x)) continue;
        CHECK_FALSE(strictlyOverlap(shownBox(p, x, b), shownBox(p, y, b)));
        CHECK_FALSE(strictlyOverlap(shownBox(p, x, lay), shownBox(p, y, lay)));
      }
  }
  MESSAGE(layouts << " layouts (" << nestedLayouts << " nested steps), " << pairs
                  << " pairs apart on screen; without the view " << overlapsWithout
                  << " overlapping pairs, with the default travel bound " << overlapsBounded << " of " << pairsBounded);
  CHECK(layouts > 100);
  CHECK(nestedLayouts > 50);
  CHECK(overlapsWithout > 20);
  CHECK(overlapsBounded < overlapsWithout);
}

TEST_CASE("explosion for a perspective view: apart with every camera of its orientation that shows every part") {
  std::mt19937 rng(5);
  ExplosionView view = obliqueView();
  view.spreadY = 0.315, view.spreadX = 0.63;  // a 35° field of view, 2:1
  ExplosionView parallel = obliqueView();
  int layouts = 0, cameras = 0, pairs = 0, overlapsParallel = 0;
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int it = 0; it < 150; ++it) {
    NestedProblem np(rng, 3);
    Planner& p = np.p;
    const PlanResult& r = p.plan();
    if (!r.solved || r.sequence.size() < 2) continue;
    ++layouts;
    const double L = np.s.as.diameter;
    ExplosionParams params;
    params.view = view;
    params.screenTravel = 1e4;  // unbounded in effect: every pair can be got apart
    const ExplosionLayout lay = p.explosion(params);
    ExplosionParams flat = params;
    flat.view = parallel;
    const ExplosionLayout flatLay = p.explosion(flat);
    for (const ExplosionLayout* l : {&lay, &flatLay}) {
      // Cameras framing what is drawn, their axes through points near its middle, near and far.
      Aabb all;
      const std::vector<Vec3> corners = drawnCorners(p, *l, all);
      for (int c = 0; c < 4; ++c) {
        const Vec3 target = all.center() + 0.3 * L * Vec3(unit(rng), unit(rng), unit(rng));
        const Perspective cam = framing(corners, view, view.spreadX, view.spreadY, target,
                                       c == 0 ? 1.0 : 1.0 + 2.0 * (unit(rng) + 1));
        int n = 0;
        const int overlaps = perspectiveOverlaps(p, r, *l, cam, n);
        if (l == &lay) {
          ++cameras;
          pairs += n;
          CHECK_MESSAGE(overlaps == 0, "it " << it << " camera " << c);
        } else {
          overlapsParallel += overlaps;
        }
      }
    }
    // The 3D invariants hold as ever.
    for (std::size_t i = 0; i < r.sequence.size(); ++i)
      for (std::size_t j = i + 1; j < r.sequence.size(); ++j) {
        const int x = r.sequence[i].partition, y = r.sequence[j].partition;
        if (nestedIn(p, x, y) || nestedIn(p, y, x)) continue;
        CHECK_FALSE(strictlyOverlap(shownBox(p, x, lay), shownBox(p, y, lay)));
      }
  }
  MESSAGE(layouts << " layouts, " << cameras << " perspective cameras, " << pairs
                  << " pairs apart in each picture; laid out for the parallel projection: " << overlapsParallel
                  << " overlaps with the same kind of cameras");
  CHECK(layouts > 50);
  CHECK(overlapsParallel > 0);  // the property is the spread's
}

TEST_CASE("screen overlap intervals: exactly the travels where the boxes overlap with the depth-grown margin") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1, 1);
  auto box = [&] {
    const Vec3 c(unit(rng), unit(rng), unit(rng)), h = 0.05 * Vec3::Ones() + 0.3 * Vec3(unit(rng), unit(rng), unit(rng)).cwiseAbs();
    return Aabb{c - h, c + h};
  };
  int blockedSamples = 0, twoIntervals = 0, checked = 0;
  for (int it = 0; it < 2000; ++it) {
    const Aabb a = box(), o = box();
    Vec3 w(unit(rng), unit(rng), unit(rng));
    if (it % 5 == 0) w.z() = 0;
    ExplosionView v;
    v.spreadX = 0.6 * (unit(rng) + 1), v.spreadY = 0.4 * (unit(rng) + 1);
    const double gap = 0.05 * (unit(rng) + 1);
    std::vector<TravelInterval> iv;
    screenOverlapIntervals(a, w, o, gap, v, iv);
    twoIntervals += iv.size() == 2;
    for (int k = 0; k <= 400; ++k) {
      const double t = -4 + 0.02 * k;
      const Aabb m = a.translated(t * w);
      const double depth = std::max(m.hi.z() - o.lo.z(), o.hi.z() - m.lo.z());
      const double gx = gap + v.spreadX * depth, gy = gap + v.spreadY * depth;
      const double slackX = m.lo.x() - o.hi.x() - gx, slackX2 = o.lo.x() - m.hi.x() - gx;
      const double slackY = m.lo.y() - o.hi.y() - gy, slackY2 = o.lo.y() - m.hi.y() - gy;
      const double worst = std::max({slackX, slackX2, slackY, slackY2});  // < 0: overlapping
      if (std::abs(worst) < 1e-9) continue;  // on a boundary
      bool in = false;
      for (const auto& [lo, hi] : iv) in = in || (lo < t && t < hi);
      ++checked;
      blockedSamples += worst < 0;
      CHECK_MESSAGE(in == (worst < 0), "it " << it << " t " << t);
    }
  }
  MESSAGE(checked << " travels checked, " << blockedSamples << " blocked, " << twoIntervals
                  << " pairs blocked on both sides of where their depths pass");
  CHECK(blockedSamples > 1000);
  CHECK(twoIntervals > 10);
}

TEST_CASE("explosion gap: a part's breadth is the middle one of its box's sizes, never under the thesis gap") {
  const ExplosionParams params;  // spacing 0.02, ownSpacing 1
  const double L = 264;          // AS1's diameter
  auto gap = [&](const Vec3& size) { return explosionGap(Aabb{Vec3(7, -3, 2), Vec3(7, -3, 2) + size}, params, L); };
  CHECK(gap(Vec3(3, 15, 20)) == doctest::Approx(15));            // AS1's nut_1, leaving through its face
  CHECK(gap(Vec3(10, 200, 10)) == doctest::Approx(10));          // a rod: as thick as it is, not as long
  CHECK(gap(Vec3(50, 1, 200)) == doctest::Approx(50));           // a plate
  CHECK(gap(Vec3(0.1, 0.3, 0.2)) == doctest::Approx(0.02 * L));  // small: the thesis's 0.02·L
  ExplosionParams thesis;
  thesis.ownSpacing = 0;
  CHECK(explosionGap(Aabb{Vec3::Zero(), Vec3(3, 15, 20)}, thesis, L) == doctest::Approx(0.02 * L));
  CHECK(explosionGap(Aabb{}, params, L) == doctest::Approx(0.02 * L));  // no geometry
}
