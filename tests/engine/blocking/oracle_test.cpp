// Blocking relations equal the independent brute-force oracle (blocking_oracle.h) on hundreds of
// random gapped scenes: every mask bit (centre samples included), every primary first-blocked
// stop and every secondary stop, for every ordered part pair.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <map>

#include "blocking_oracle.h"
#include "engine/preprocess/cspace/blocking.h"
#include "scene_util.h"
#include "test_effort.h"

using namespace dismantle;
using namespace dismantle::test;

namespace {

struct Tally {
  long bits = 0, centreBits = 0, centreBlocked = 0, partialMasks = 0, primaries = 0, primaryBlockers = 0,
       stops = 0, stopsBlocked = 0, bad = 0;
};

void compareScene(const PreparedScene& ps, Tally& t, int sceneIndex) {
  const StaticInfo& info = ps.info;
  const int np = static_cast<int>(ps.as.parts.size());
  const int res = info.params.res, n = info.params.stops;
  const int centre = centreSample(res);
  for (int a = 0; a < np; ++a) {
    if (info.fixed[a]) continue;
    const OracleActions o = oracleBlocking(ps.as, info, a);
    const PartActions& acts = info.actions[a];
    for (std::size_t k = 0; k < acts.singular.size(); ++k) {
      std::map<int, SampleMask> mine;
      for (const SingularBlocker& b : acts.singular[k].blockers) mine[b.part] = b.mask;
      for (int b = 0; b < np; ++b) {
        if (b == a) continue;
        const SampleMask m = mine.count(b) ? mine[b] : 0, e = o.masks[k][b];
        t.bits += res * res;
        ++t.centreBits;
        t.centreBlocked += (e >> centre) & 1;
        t.partialMasks += (e != 0 && e != fullMask(res));
        if (m != e) {
          ++t.bad;
          if (t.bad < 10)
            std::printf("scene %d: S%zu part %d vs %d: mask %llx, oracle %llx\n", sceneIndex, k, a, b,
                        static_cast<unsigned long long>(m), static_cast<unsigned long long>(e));
        }
      }
    }
    for (std::size_t k = 0; k < acts.dual.size(); ++k) {
      std::map<int, int> first;
      std::map<int, std::vector<bool>> sec;
      for (const PrimaryBlocker& b : acts.dual[k].primaryBlockers) first[b.part] = b.firstBlockedStop;
      for (const SecondaryBlocker& b : acts.dual[k].secondaryBlockers) {
        std::vector<bool> v(n, false);
        for (const StopRange& r : b.stops)
          for (int q = r.first; q <= r.last; ++q) v[q] = true;
        sec[b.part] = v;
      }
      for (int b = 0; b < np; ++b) {
        if (b == a) continue;
        const int f = first.count(b) ? first[b] : -1;
        ++t.primaries;
        t.primaryBlockers += o.first[k][b] >= 0;
        if (f != o.first[k][b]) {
          ++t.bad;
          if (t.bad < 10) std::printf("scene %d: D%zu part %d vs %d: first %d, oracle %d\n", sceneIndex, k, a, b, f, o.first[k][b]);
        }
        const std::vector<bool> v = sec.count(b) ? sec[b] : std::vector<bool>(n, false);
        for (int q = 0; q < n; ++q) {
          ++t.stops;
          t.stopsBlocked += o.secondary[k][b][q];
          if (v[q] != o.secondary[k][b][q]) {
            ++t.bad;
            if (t.bad < 10)
              std::printf("scene %d: D%zu part %d vs %d stop %d: %d, oracle %d\n", sceneIndex, k, a, b, q,
                          static_cast<int>(v[q]), static_cast<int>(o.secondary[k][b][q]));
          }
        }
      }
    }
  }
}

}  // namespace

TEST_CASE("blocking equals the brute-force oracle on random gapped scenes") {
  std::mt19937_64 rng(20261213);
  std::normal_distribution<double> N(0, 1);
  Tally t;
  int scenes = 0;
  const double fovs[3] = {2.0, 12.0, 30.0};
  const int draws = effort(240, 60);
  for (int s = 0; s < draws; ++s) {
    SceneSpec spec = randomScene(rng, 5);
    if (spec.parts.size() < 2) continue;
    Vec3 e(N(rng), N(rng), N(rng));
    e.normalize();
    Vec3 q = e.cross(Vec3(N(rng), N(rng), N(rng)));
    q.normalize();
    PreparedScene ps = prepareScene(spec, 5, fovs[s % 3], 23, {e}, {q});
    NullTaskContext ctx;
    cspace::computeBlocking(ps.as, ps.info, ctx, {true, false});
    compareScene(ps, t, s);
    ++scenes;
  }
  MESSAGE("scenes " << scenes << ", mask bits " << t.bits << " (centre " << t.centreBits << ", blocked "
                    << t.centreBlocked << ", partial masks " << t.partialMasks << "), primaries " << t.primaries
                    << " (blockers " << t.primaryBlockers << "), stops " << t.stops << " (blocked " << t.stopsBlocked
                    << "), disagreements " << t.bad);
  CHECK(scenes >= draws * 5 / 6);
  CHECK(t.centreBlocked > 100 * draws / 240);
  CHECK(t.partialMasks > 50 * draws / 240);
  CHECK(t.primaryBlockers > 100 * draws / 240);
  CHECK(t.bad == 0);
}
