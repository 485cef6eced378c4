#include "relation_check_util.h"

#include <cstdlib>
#include <random>
#include <set>
#include <sstream>
#include <tuple>

#include "engine/core/task.h"
#include "engine/geometry/triangle_distance.h"
#include "engine/preprocess/cspace/blocking.h"
#include "engine/preprocess/cspace/mesh_topology.h"
#include "engine/preprocess/cspace/sample_directions_impl.h"
#include "engine/preprocess/pipeline.h"
#include "engine/preprocess/stages.h"
#include "start_sweep_oracle.h"

namespace dismantle::test {
namespace {

int firstStopOf(const DualAction& d, int b) {
  for (const PrimaryBlocker& pb : d.primaryBlockers)
    if (pb.part == b) return pb.firstBlockedStop;
  return -1;
}

bool inSecondary(const DualAction& d, int b, int k) {
  for (const SecondaryBlocker& sb : d.secondaryBlockers)
    if (sb.part == b)
      for (const StopRange& r : sb.stops)
        if (r.first <= k && k <= r.last) return true;
  return false;
}

SampleMask maskOf(const SingularAction& s, int b) {
  for (const SingularBlocker& sb : s.blockers)
    if (sb.part == b) return sb.mask;
  return 0;
}

// The parts' shrunk meshes at their places, and the random choices both checks make.
struct Scene {
  const Assembly& as;
  const StaticInfo& info;
  std::vector<PlacedShape> shapes;
  std::vector<int> movers;
  std::mt19937_64 rng;
  double eta;

  Scene(const Assembly& a, const StaticInfo& i, std::uint64_t seed)
      : as(a), info(i), rng(seed), eta(1e-9 * i.diameter) {
    std::vector<bool> solid(as.groups.size());
    for (std::size_t g = 0; g < as.groups.size(); ++g) solid[g] = cspace::buildTopology(info.shrunkShapes[g]).cullable;
    for (const Part& p : as.parts) shapes.push_back(placeShape(info.shrunkShapes[p.group], p.offset, solid[p.group]));
    for (int q = 0; q < static_cast<int>(as.parts.size()); ++q)
      if (!info.fixed[q]) movers.push_back(q);
  }
  int pick(int m) { return std::uniform_int_distribution<int>(0, m - 1)(rng); }
  // A part other than a whose box is within a tenth of the assembly diagonal of a's; -1 if none.
  int nearPart(int a) {
    std::vector<int> near;
    const Aabb boxA = shapes[a].mesh.bbox();
    const double reach = 0.1 * info.diameter;
    for (int q = 0; q < static_cast<int>(as.parts.size()); ++q)
      if (q != a && boxDistanceSq(boxA, shapes[q].mesh.bbox()) <= reach * reach) near.push_back(q);
    return near.empty() ? -1 : near[pick(static_cast<int>(near.size()))];
  }
};

}  // namespace

void Tally::wrong(bool falselyFree, const std::string& what) {
  (falselyFree ? falseFree : falseBlocked)++;
  if (errors.size() < 12) errors.push_back((falselyFree ? "false free: " : "false blocked: ") + what);
}

int samplesPerScene(int fallback) {
  const char* v = std::getenv("DISMANTLE_ORACLE_SAMPLES");
  return v ? std::max(1, std::atoi(v)) : fallback;
}

StaticInfo preprocessExactly(const Assembly& as, const std::string& name) {
  PreprocessStages stages = cpuStages();
  stages.blocking = [](const Assembly& a, StaticInfo& info, TaskContext& ctx) {
    cspace::computeBlocking(a, info, ctx, cspace::BlockingOptions{true, false});
  };
  PreprocessParams params;
  params.backend = "cpu";
  NullTaskContext ctx;
  return runPipeline(as, params, ctx, "test:" + name, stages, "cpu");
}

std::vector<std::string> dataModels(const char* allVar) {
  std::vector<std::string> models = {"iv_vise/vise.iv", "brep_mal_nut_rod_screw/derived/mal_assembly.obj",
                                     "iv_simpleEngine/simpleEngine.iv", "step_as1-oc-214/derived/as1-oc-214.glb"};
  const char* all = std::getenv(allVar);
  if (all && std::string(all) == "all") {
    models.push_back("gltf_2CylinderEngine/2CylinderEngine.gltf");
    models.push_back("obj_asap_beam_assembly/derived/beam_assembly_from_viz_data.glb");
  }
  return models;
}

std::string testDataDir() {
  const char* v = std::getenv("DISMANTLE_TEST_DATA_DIR");
  return v ? v : DISMANTLE_TEST_DATA;
}

void checkDualChains(const Assembly& as, const StaticInfo& info, std::uint64_t seed, int samples,
                     const std::string& label, Tally& tally) {
  Scene sc(as, info, seed);
  const int n = info.params.stops;
  const double delta = info.delta, margin = 1e-6 * delta;
  std::vector<int> movers;
  for (int a : sc.movers)
    if (!info.actions[a].dual.empty()) movers.push_back(a);
  if (movers.empty() || as.parts.size() < 2) return;
  std::set<std::tuple<int, int, int>> primariesDone;
  for (int s = 0; s < samples; ++s) {
    const int a = movers[sc.pick(static_cast<int>(movers.size()))];
    const int k = sc.pick(static_cast<int>(info.actions[a].dual.size()));
    const DualAction& d = info.actions[a].dual[k];
    const int b = !d.primaryBlockers.empty() && sc.pick(2) == 0
                      ? d.primaryBlockers[sc.pick(static_cast<int>(d.primaryBlockers.size()))].part
                      : sc.nearPart(a);
    if (b < 0) continue;
    const PlacedShape &A = sc.shapes[a], &B = sc.shapes[b];
    const int f = firstStopOf(d, b);
    std::ostringstream what;
    what << label << ": " << as.parts[a].name << " dual " << k << " (p " << d.primary.transpose() << ", s "
         << d.secondary.transpose() << ") vs " << as.parts[b].name << ", first blocked stop " << f;
    if (primariesDone.insert({a, k, b}).second) {
      ++tally.primaries;
      const double freeLen = (f >= 2 ? (f - 1) * delta : f < 0 ? (n - 1) * delta : 0) - margin;
      if (freeLen > 0 && motionHits(A, Vec3::Zero(), B, d.primary * freeLen, SweepExtent::Segment, sc.eta))
        tally.wrong(true, what.str() + ": touches before stop " + std::to_string(f < 0 ? n - 1 : f - 1));
      if (f >= 1 && !motionHits(A, Vec3::Zero(), B, d.primary * (f * delta + margin), SweepExtent::Segment, sc.eta))
        tally.wrong(false, what.str() + ": no contact by stop " + std::to_string(f));
    }
    // A secondary stop where it matters: before the primary blocks (any stop when it never does).
    const int q = sc.pick(f >= 1 ? f : n);
    ++tally.secondaries;
    const bool listed = inSecondary(d, b, q);
    const bool hits = motionHits(A, d.primary * (q * delta), B, d.secondary, SweepExtent::Ray, sc.eta);
    if (listed != hits)
      tally.wrong(hits, what.str() + ", secondary at stop " + std::to_string(q) + (listed ? " listed" : " not listed"));
  }
}

void checkSingularMasks(const Assembly& as, const StaticInfo& info, std::uint64_t seed, int samples,
                        const std::string& label, Tally& tally) {
  Scene sc(as, info, seed);
  const int res = info.params.res;
  const double h = std::tan(info.params.fovDeg * 3.14159265358979323846 / 360.0);
  std::vector<int> movers;
  for (int a : sc.movers)
    if (!info.actions[a].singular.empty()) movers.push_back(a);
  if (movers.empty() || as.parts.size() < 2) return;
  for (int s = 0; s < samples; ++s) {
    const int a = movers[sc.pick(static_cast<int>(movers.size()))];
    const int k = sc.pick(static_cast<int>(info.actions[a].singular.size()));
    const SingularAction& act = info.actions[a].singular[k];
    const int b = !act.blockers.empty() && sc.pick(2) == 0
                      ? act.blockers[sc.pick(static_cast<int>(act.blockers.size()))].part
                      : sc.nearPart(a);
    if (b < 0) continue;
    const SampleMask mask = maskOf(act, b);
    double u[3], w[3];
    cspace::frustumBasis(act.dir.data(), u, w);
    for (int j = 0; j < res; ++j)
      for (int i = 0; i < res; ++i) {
        if (res > 1 && sc.pick(3) != 0 && !(i == res / 2 && j == res / 2)) continue;  // centre and a third of the rest
        double dir[3];
        cspace::sampleDirection(act.dir.data(), u, w, h, res, i, j, dir);
        ++tally.singular;
        const bool listed = (mask >> (j * res + i)) & 1;
        const bool hits = motionHits(sc.shapes[a], Vec3::Zero(), sc.shapes[b], Vec3(dir[0], dir[1], dir[2]),
                                     SweepExtent::Ray, sc.eta);
        if (listed != hits) {
          std::ostringstream what;
          what << label << ": " << as.parts[a].name << " along (" << act.dir.transpose() << ") sample " << i << "," << j
               << " vs " << as.parts[b].name << (listed ? " listed" : " not listed");
          tally.wrong(hits, what.str());
        }
      }
  }
}

}  // namespace dismantle::test
