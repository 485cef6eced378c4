// Issue 11: the blocking stage builds only the C-space primitives some query can reach
// (engine/preprocess/cspace/query_region.h). The region must cover every point of every query
// (else a hit could be lost), must leave something out (else it is no use), and the relations
// built from it must equal those of the whole obstacles, bit for bit.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <random>

#include "cad_like_util.h"
#include "engine/core/task.h"
#include "engine/preprocess/cspace/blocking.h"
#include "engine/preprocess/cspace/query_region.h"
#include "engine/preprocess/cspace/sample_directions_impl.h"
#include "engine/preprocess/pipeline.h"
#include "engine/preprocess/stages.h"
#include "engine/io/load.h"
#include "relation_check_util.h"
#include "scene_util.h"
#include "test_effort.h"

using namespace dismantle;
using namespace dismantle::test;

namespace {

Vec3 randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Vec3 v(g(rng), g(rng), g(rng));
  return v.normalized();
}

// Queries of one random job: singular cones (res² samples of a 2°–20° frustum), secondary strips
// (one direction, a run of stops), single rays and primary segments, all from random origins.
struct RandomJob {
  std::vector<cspace::AnyHitQuery> rays;
  std::vector<cspace::FirstStopQuery> segs;
  double delta = 0.05;
};

RandomJob randomJob(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-3, 3), fov(2, 20);
  RandomJob j;
  auto origin = [&](double* o) {
    for (int c = 0; c < 3; ++c) o[c] = u(rng);
  };
  for (int k = 0; k < 3; ++k) {  // singular actions
    double o[3], d[3], uu[3], w[3];
    origin(o);
    const Vec3 dir = randomUnit(rng);
    for (int c = 0; c < 3; ++c) d[c] = dir[c];
    cspace::frustumBasis(d, uu, w);
    const double h = std::tan(0.5 * fov(rng) * 3.141592653589793 / 180);
    for (int i = 0; i < 5; ++i)
      for (int jj = 0; jj < 5; ++jj) {
        cspace::AnyHitQuery q{};
        for (int c = 0; c < 3; ++c) q.r.o[c] = o[c];
        cspace::sampleDirection(d, uu, w, h, 5, i, jj, q.d);
        j.rays.push_back(q);
      }
  }
  for (int k = 0; k < 3; ++k) {  // dual actions: secondary stops 3..40 and the primary
    double o[3];
    origin(o);
    const Vec3 p = randomUnit(rng), s = p.cross(randomUnit(rng)).normalized();
    for (int st = 3; st <= 40; ++st) {
      cspace::AnyHitQuery q{};
      for (int c = 0; c < 3; ++c) q.r.o[c] = o[c], q.r.p[c] = p[c], q.d[c] = s[c];
      q.r.T = st * j.delta;
      j.rays.push_back(q);
    }
    cspace::FirstStopQuery f{};
    for (int c = 0; c < 3; ++c) f.o[c] = o[c], f.p[c] = p[c];
    f.lastStop = 60;
    j.segs.push_back(f);
  }
  cspace::AnyHitQuery lone{};  // a single ray
  origin(lone.r.o);
  const Vec3 d = randomUnit(rng);
  for (int c = 0; c < 3; ++c) lone.d[c] = d[c];
  j.rays.push_back(lone);
  return j;
}

}  // namespace

TEST_CASE("a query region covers every point its queries reach and leaves the rest out") {
  std::mt19937_64 rng(11);
  const double lo[3] = {-2, -2.5, -1.5}, hi[3] = {2.5, 2, 3};
  int covered = 0, outside = 0, probes = 0;
  for (int s = 0; s < effort(40, 8); ++s) {
    const RandomJob j = randomJob(rng);
    for (const int cells : {16, 64}) {
      const std::optional<cspace::QueryRegion> r =
          cspace::QueryRegion::of(j.rays, j.segs, j.delta, lo, hi, cells);
      REQUIRE(r.has_value());
      CHECK(r->families() == 3 + 3 + 3 + 1);  // the runs are recognised as families
      std::uniform_real_distribution<double> t01(0, 1);
      auto inBox = [&](const Vec3& x) {
        for (int c = 0; c < 3; ++c)
          if (x[c] < lo[c] || x[c] > hi[c]) return false;
        return true;
      };
      auto probe = [&](const Vec3& x) {
        if (!inBox(x)) return;
        const double p[3] = {x[0], x[1], x[2]};
        ++probes;
        if (r->mayMeet(p, p)) ++covered;
        else FAIL_CHECK("a query point is outside its region: " << x.transpose());
      };
      for (const cspace::AnyHitQuery& q : j.rays) {
        const Vec3 o(q.r.o[0] + q.r.T * q.r.p[0], q.r.o[1] + q.r.T * q.r.p[1], q.r.o[2] + q.r.T * q.r.p[2]);
        const Vec3 d(q.d[0], q.d[1], q.d[2]);
        for (int k = 0; k < 20; ++k) probe(o + 12 * t01(rng) * d);
      }
      for (const cspace::FirstStopQuery& f : j.segs) {
        const Vec3 o(f.o[0], f.o[1], f.o[2]), p(f.p[0], f.p[1], f.p[2]);
        for (int k = 0; k < 20; ++k) probe(o + t01(rng) * f.lastStop * j.delta * p);
      }
      // Random small boxes: most of the obstacle's box is out of every query's reach.
      std::uniform_real_distribution<double> ux(lo[0], hi[0]), uy(lo[1], hi[1]), uz(lo[2], hi[2]);
      for (int k = 0; k < 200; ++k) {
        const double a[3] = {ux(rng), uy(rng), uz(rng)}, b[3] = {a[0] + 0.01, a[1] + 0.01, a[2] + 0.01};
        outside += !r->mayMeet(a, b);
      }
      CHECK(r->reachedFraction() < 0.9);
    }
  }
  MESSAGE(probes << " query points covered: " << covered << "; random boxes left out: " << outside);
  CHECK(covered == probes);
  CHECK(probes > 1000);
  CHECK(outside > 1000);
}

TEST_CASE("building only what the queries reach gives the relations of the whole obstacles") {
  cspace::BlockingOptions whole{true, true}, pruned{true, true};
  whole.pruneFromCandidates = ~std::uint64_t{0};
  pruned.pruneFromCandidates = 0;  // every obstacle, however small
  std::uint64_t prunedCandidates = 0, regions = 0;
  int compared = 0;
  auto compare = [&](PreparedScene& ps, bool occlusion, const std::string& label) {
    PreparedScene other = ps;
    NullTaskContext ctx;
    whole.occlusion = pruned.occlusion = occlusion;
    cspace::BlockingStats st;
    cspace::computeBlocking(ps.as, ps.info, ctx, whole);
    cspace::computeBlocking(other.as, other.info, ctx, pruned, &st);
    INFO(label << ", occlusion " << occlusion);
    CHECK(sameRelations(ps.info.actions, other.info.actions));
    prunedCandidates += st.cull.prunedTriangles + st.cull.prunedQuads;
    regions += st.regions;
    ++compared;
  };
  SUBCASE("random scenes, world axes and random extra directions") {
    std::mt19937_64 rng(77);
    for (int s = 0; s < effort(60, 12); ++s) {
      SceneSpec spec = randomScene(rng, 7);
      spec.fixed.assign(spec.parts.size(), false);
      if (s % 3 != 2) spec.fixed[0] = true;
      std::vector<Vec3> extra, perp;
      if (s % 2) {  // tilted directions: the families are not axis-aligned
        const Vec3 e = randomUnit(rng);
        extra.push_back(e);
        perp.push_back(e.cross(randomUnit(rng)).normalized());
      }
      PreparedScene ps = prepareScene(spec, (s % 2) ? 5 : 3, (s % 4 == 1) ? 12.0 : 2.0, 63, extra, perp);
      if (ps.as.parts.size() < 2) continue;
      compare(ps, s % 4 != 3, "scene " + std::to_string(s));
    }
  }
  SUBCASE("CAD-like scenes and small data models through the pipeline") {
    std::mt19937_64 rng(18);
    std::vector<Assembly> models;
    for (int s = 0; s < effort(5, 2); ++s) models.push_back(buildAssembly(cadLikeScene(rng, s % 5), "cad-like", "memory"));
    for (const char* m : {"iv_vise/vise.iv", "step_as1-oc-214/derived/as1-oc-214.glb"})
      models.push_back(loadAssembly(testDataDir() + "/" + m));
    for (const Assembly& as : models) {
      // The pipeline up to the blocking stage once; then blocking both ways on copies.
      PreprocessStages stages = cpuStages();
      StaticInfo prepared;
      stages.blocking = [&](const Assembly&, StaticInfo& info, TaskContext&) { prepared = info; };
      PreprocessParams params;
      params.backend = "cpu";
      NullTaskContext ctx;
      (void)runPipeline(as, params, ctx, "test", stages, "cpu");
      PreparedScene ps{as, prepared};
      compare(ps, true, as.file);
    }
  }
  MESSAGE(compared << " models compared; " << regions << " obstacles built from their regions, " << prunedCandidates
                   << " candidate primitives left out");
  CHECK(compared > 0);
  CHECK(regions > 0);
  CHECK(prunedCandidates > 0);
}

// Part pairs in the same relative place ask the same queries; the region keeps one family of each
// and its grid is the one of the queries without the copies (every cell's answer compared).
TEST_CASE("a query region of repeated queries is the region of one copy of them") {
  std::mt19937_64 rng(13);
  const double lo[3] = {-2, -2.5, -1.5}, hi[3] = {2.5, 2, 3};
  for (int s = 0; s < effort(10, 3); ++s) {
    const RandomJob j = randomJob(rng);
    RandomJob twice = j;
    twice.rays.insert(twice.rays.end(), j.rays.begin(), j.rays.end());
    twice.segs.insert(twice.segs.end(), j.segs.begin(), j.segs.end());
    const auto one = cspace::QueryRegion::of(j.rays, j.segs, j.delta, lo, hi, 32);
    const auto two = cspace::QueryRegion::of(twice.rays, twice.segs, twice.delta, lo, hi, 32);
    REQUIRE(one.has_value());
    REQUIRE(two.has_value());
    CHECK(two->families() == one->families());
    CHECK(two->bits() == one->bits());
    CHECK(two->sums() == one->sums());
  }
}

// The prefix sums answer every box larger than a few cells: each one's count of reached cells,
// inclusion–exclusion over 8 corners, against the bits counted one by one. Without hostSums (a
// caster that computes them itself) the bits are the same and the host answers nothing.
TEST_CASE("a query region's prefix sums count its reached cells") {
  std::mt19937_64 rng(17);
  const double lo[3] = {-2, -2.5, -1.5}, hi[3] = {2.5, 2, 3};
  std::size_t boxes = 0, reachedBoxes = 0;
  for (int s = 0; s < effort(10, 3); ++s) {
    const RandomJob j = randomJob(rng);
    for (const int cells : {16, 33, 64}) {
      const auto r = cspace::QueryRegion::of(j.rays, j.segs, j.delta, lo, hi, cells);
      REQUIRE(r.has_value());
      const cspace::RegionGrid g = r->grid();
      CHECK(r->sums().size() == r->sumCount());
      std::uniform_int_distribution<int> cell(0, g.n[0]);
      for (int k = 0; k < 300; ++k) {
        int b[3], e[3];
        for (int c = 0; c < 3; ++c) {
          b[c] = cell(rng) % g.n[c];
          e[c] = std::min(g.n[c], b[c] + 1 + cell(rng) % 12);
        }
        std::uint32_t brute = 0;
        for (int x = b[0]; x < e[0]; ++x)
          for (int y = b[1]; y < e[1]; ++y)
            for (int z = b[2]; z < e[2]; ++z) brute += g.bit(x, y, z);
        const std::uint32_t counted = g.at(e[0], e[1], e[2]) - g.at(b[0], e[1], e[2]) - g.at(e[0], b[1], e[2]) -
                                      g.at(e[0], e[1], b[2]) + g.at(b[0], b[1], e[2]) + g.at(b[0], e[1], b[2]) +
                                      g.at(e[0], b[1], b[2]) - g.at(b[0], b[1], b[2]);
        REQUIRE(counted == brute);
        ++boxes;
        reachedBoxes += brute > 0;
      }
      const auto bare = cspace::QueryRegion::of(j.rays, j.segs, j.delta, lo, hi, cells, false);
      REQUIRE(bare.has_value());
      CHECK(bare->bits() == r->bits());
      CHECK(bare->sums().empty());
      CHECK(bare->sumCount() == r->sumCount());
      const double p[3] = {0, 0, 0};
      CHECK_THROWS_AS((void)bare->mayMeet(p, p), Error);
    }
  }
  MESSAGE(boxes << " cell boxes counted, " << reachedBoxes << " with reached cells");
  CHECK(reachedBoxes > 0);
  CHECK(reachedBoxes < boxes);
}
