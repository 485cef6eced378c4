// Fixed-part occlusion (SPEC §3.8) omits exactly what blocking.h documents, and results do not
// depend on the number of threads.
#include <doctest/doctest.h>

#include <tbb/global_control.h>

#include <map>

#include "engine/preprocess/cspace/blocking.h"
#include "scene_util.h"

using namespace dismantle;
using namespace dismantle::test;

namespace {

std::vector<bool> stopSet(const std::vector<StopRange>& r, int n) {
  std::vector<bool> v(n, false);
  for (const StopRange& s : r)
    for (int q = s.first; q <= s.last; ++q) v[q] = true;
  return v;
}

struct Counts {
  long deadBits = 0, deadStops = 0, liveChecked = 0, omittedPrimaries = 0, bad = 0;
};

// exact: occlusion off; occ: occlusion on. Checks the contract of blocking.h.
void checkContract(const StaticInfo& exact, const StaticInfo& occ, Counts& c) {
  const int n = exact.params.stops;
  for (std::size_t a = 0; a < exact.actions.size(); ++a) {
    if (exact.fixed[a]) continue;
    const PartActions &E = exact.actions[a], &O = occ.actions[a];
    for (std::size_t k = 0; k < E.singular.size(); ++k) {
      std::map<int, SampleMask> e, o;
      for (const auto& b : E.singular[k].blockers) e[b.part] = b.mask;
      for (const auto& b : O.singular[k].blockers) o[b.part] = b.mask;
      SampleMask dead = 0;
      for (const auto& [p, m] : e)
        if (exact.fixed[p]) dead |= m;
      for (const auto& [p, m] : e) {
        const SampleMask om = o.count(p) ? o[p] : 0;
        if (exact.fixed[p]) {
          c.bad += om != m;
          continue;
        }
        c.bad += (om & ~dead) != (m & ~dead);  // live bits exact
        c.bad += (m & dead & ~om) != 0;        // dead bits conservative
        c.deadBits += __builtin_popcountll(dead);
        c.liveChecked += 1;
      }
      for (const auto& [p, m] : o) c.bad += !e.count(p) && (m & ~dead) != 0;  // nothing new on live bits
    }
    for (std::size_t k = 0; k < E.dual.size(); ++k) {
      std::map<int, int> fe, fo;
      for (const auto& b : E.dual[k].primaryBlockers) fe[b.part] = b.firstBlockedStop;
      for (const auto& b : O.dual[k].primaryBlockers) fo[b.part] = b.firstBlockedStop;
      int fFix = n;
      for (const auto& [p, f] : fe)
        if (exact.fixed[p]) fFix = std::min(fFix, f);
      std::vector<bool> deadStop(n, false);
      for (int q = fFix; q < n; ++q) deadStop[q] = true;
      std::map<int, std::vector<bool>> se, so;
      for (const auto& b : E.dual[k].secondaryBlockers) se[b.part] = stopSet(b.stops, n);
      for (const auto& b : O.dual[k].secondaryBlockers) so[b.part] = stopSet(b.stops, n);
      for (const auto& [p, v] : se)
        if (exact.fixed[p])
          for (int q = 0; q < n; ++q) deadStop[q] = deadStop[q] || v[q];
      for (const auto& [p, f] : fe) {
        const bool listed = fo.count(p) > 0;
        if (exact.fixed[p] || f < fFix)
          c.bad += !listed || fo[p] != f;
        else {
          c.bad += listed;
          ++c.omittedPrimaries;
        }
      }
      for (const auto& [p, f] : fo) c.bad += !fe.count(p);
      for (const auto& [p, v] : se) {
        const std::vector<bool> ov = so.count(p) ? so[p] : std::vector<bool>(n, false);
        for (int q = 0; q < n; ++q) {
          if (exact.fixed[p] || !deadStop[q])
            c.bad += ov[q] != v[q];
          else {
            c.bad += v[q] && !ov[q];
            ++c.deadStops;
          }
        }
      }
      for (const auto& [p, v] : so)
        if (!se.count(p))
          for (int q = 0; q < n; ++q) c.bad += v[q] && !deadStop[q];
    }
  }
}


}  // namespace

TEST_CASE("fixed-part occlusion omits only what blocking.h documents") {
  std::mt19937_64 rng(4242);
  Counts c;
  int withFixed = 0;
  for (int s = 0; s < 120; ++s) {
    SceneSpec spec = randomScene(rng, 6);
    if (spec.parts.size() < 3) continue;
    spec.fixed.assign(spec.parts.size(), false);
    spec.fixed[0] = true;
    if (s % 2) spec.fixed[1] = true;
    PreparedScene exact = prepareScene(spec, 3, 8.0, 31);
    PreparedScene occ = exact;
    NullTaskContext ctx;
    cspace::BlockingStats stats;
    cspace::computeBlocking(exact.as, exact.info, ctx, {true, false});
    cspace::computeBlocking(occ.as, occ.info, ctx, {true, true}, &stats);
    checkContract(exact.info, occ.info, c);
    ++withFixed;
  }
  MESSAGE("scenes " << withFixed << ", dead bits seen " << c.deadBits << ", dead stops " << c.deadStops
                    << ", omitted primaries " << c.omittedPrimaries << ", violations " << c.bad);
  CHECK(withFixed > 80);
  CHECK(c.deadStops > 1000);
  CHECK(c.bad == 0);
}

TEST_CASE("a separator in the middle halves the evaluated work") {
  // two rows of blocks on either side of a fixed wall (Fig. 3.15): rays through the wall are dead
  SceneSpec s;
  for (int i = 0; i < 6; ++i) {
    RawPart p;
    p.name = "b" + std::to_string(i);
    const double x = i < 3 ? i * 1.1 : i * 1.1 + 1.2;
    p.mesh = boxMesh(Vec3(x, 0, 0), Vec3(x + 1, 1, 1));
    s.parts.push_back(p);
  }
  RawPart wall;
  wall.name = "separator";
  wall.mesh = boxMesh(Vec3(3.35, -2, -2), Vec3(3.45, 3, 3));
  s.parts.push_back(wall);
  s.fixed.assign(s.parts.size(), false);
  s.fixed.back() = true;
  PreparedScene a = prepareScene(s, 5, 2.0, 255), b = a;
  NullTaskContext ctx;
  cspace::BlockingStats on, off;
  cspace::computeBlocking(a.as, a.info, ctx, {true, true}, &on);
  cspace::computeBlocking(b.as, b.info, ctx, {true, false}, &off);
  MESSAGE("rays cast with occlusion " << on.raysCast << ", without " << off.raysCast << ", filled as dead "
                                      << on.deadSkipped);
  CHECK(on.raysCast < off.raysCast);
  CHECK(on.deadSkipped > 0);
  Counts c;
  checkContract(b.info, a.info, c);
  CHECK(c.bad == 0);
}

TEST_CASE("results do not depend on the number of threads") {
  std::mt19937_64 rng(77);
  for (int s = 0; s < 6; ++s) {
    SceneSpec spec = randomScene(rng, 6);
    PreparedScene one = prepareScene(spec, 5, 4.0, 63), many = one;
    NullTaskContext ctx;
    {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
      cspace::computeBlocking(one.as, one.info, ctx, {true, true});
    }
    cspace::computeBlocking(many.as, many.info, ctx, {true, true});
    CHECK(sameRelations(one.info.actions, many.info.actions));
  }
}
