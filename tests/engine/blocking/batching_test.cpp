// The one blocking orchestration (engine/preprocess/cspace/blocking.h) hands its queries to a
// RayCaster in batches of group pairs and builds the next batch while one is answered: neither
// the batch size nor the caster's timing may change a relation, a wrong caster is an error, and
// a cancel during a cast stops the stage.
#include <doctest/doctest.h>

#include <atomic>
#include <random>

#include "engine/core/error.h"
#include "engine/preprocess/cspace/blocking.h"
#include "scene_util.h"

using namespace dismantle;
using namespace dismantle::test;

namespace {

// The CPU caster, counting its calls and the largest batch; optionally cancelling ctx on the
// first call or dropping an answer.
class ProbeCaster : public cspace::RayCaster {
 public:
  RecordingTaskContext* cancelOnCast = nullptr;
  bool dropAnswer = false;
  std::uint64_t budget = 1;
  int calls = 0;
  std::size_t largestBatch = 0, obstacles = 0;

  std::string name() const override { return "probe"; }
  void prepare(const std::vector<cspace::MeshTopology>& t) override { cpu_.prepare(t); }
  void cast(std::vector<cspace::CastJob>& jobs, double delta, TaskContext& ctx) override {
    ++calls;
    largestBatch = std::max(largestBatch, jobs.size());
    obstacles += jobs.size();
    if (cancelOnCast) cancelOnCast->cancel();
    cpu_.cast(jobs, delta, ctx);
    if (dropAnswer)
      for (cspace::CastJob& j : jobs)
        if (!j.hit.empty()) {
          j.hit.pop_back();
          break;
        }
  }
  std::uint64_t candidateBudget() const override { return budget; }

 private:
  cspace::CpuRayCaster cpu_;
};

PreparedScene randomPrepared(std::mt19937_64& rng, int s) {
  SceneSpec spec = randomScene(rng, 7);
  spec.fixed.assign(spec.parts.size(), false);
  if (s % 3 != 2) spec.fixed[0] = true;  // most scenes exercise occlusion's dead work
  return prepareScene(spec, (s % 2) ? 5 : 3, 6.0, 63);
}

}  // namespace

TEST_CASE("batching does not change the relations") {
  std::mt19937_64 rng(1234);
  int scenes = 0, multiBatch = 0;
  std::size_t relations = 0;
  for (int s = 0; s < 60; ++s) {
    PreparedScene ref = randomPrepared(rng, s);
    if (ref.as.parts.size() < 2) continue;
    PreparedScene one = ref, small = ref;
    NullTaskContext ctx;
    const bool occlusion = s % 4 != 3;
    cspace::computeBlocking(ref.as, ref.info, ctx, {true, occlusion});  // the CPU caster's budget
    ProbeCaster perGroupPair;  // budget 1: every batch one group pair
    cspace::BlockingStats st;
    cspace::computeBlocking(one.as, one.info, ctx, {true, occlusion}, perGroupPair, &st);
    ProbeCaster few;
    few.budget = 3000;
    cspace::computeBlocking(small.as, small.info, ctx, {true, occlusion}, few);
    INFO("scene " << s << ", " << ref.as.parts.size() << " parts, occlusion " << occlusion);
    CHECK(sameRelations(ref.info.actions, one.info.actions));
    CHECK(sameRelations(ref.info.actions, small.info.actions));
    // The comparison itself sees a single changed bit.
    for (PartActions& pa : small.info.actions)
      if (!pa.singular.empty() && !pa.singular[0].blockers.empty()) {
        pa.singular[0].blockers[0].mask ^= 1;
        CHECK_FALSE(sameRelations(ref.info.actions, small.info.actions));
        break;
      }
    CHECK(perGroupPair.largestBatch <= 1);
    CHECK(st.castCalls == static_cast<std::uint64_t>(perGroupPair.calls));
    CHECK(st.groupPairsBuilt == perGroupPair.obstacles);
    CHECK(st.raysCast == st.anyHitQueries + st.firstStopQueries);
    multiBatch += perGroupPair.calls > 1;
    for (const PartActions& a : ref.info.actions) {
      for (const SingularAction& x : a.singular) relations += x.blockers.size();
      for (const DualAction& d : a.dual) relations += d.primaryBlockers.size() + d.secondaryBlockers.size();
    }
    ++scenes;
  }
  MESSAGE(scenes << " scenes, " << relations << " relations, " << multiBatch << " cast in several batches");
  CHECK(scenes > 40);
  CHECK(multiBatch > 20);
  CHECK(relations > 1000);  // the scenes do block each other
}

TEST_CASE("a caster that leaves a query unanswered is an internal error") {
  std::mt19937_64 rng(9);
  for (int s = 0; s < 20; ++s) {
    PreparedScene ps = randomPrepared(rng, s);
    ProbeCaster bad;
    bad.dropAnswer = true;
    NullTaskContext ctx;
    cspace::BlockingStats st;
    bool threw = false;
    try {
      cspace::computeBlocking(ps.as, ps.info, ctx, {true, false}, bad, &st);
    } catch (const Error& e) {
      threw = true;
      CHECK(std::string(e.what()).find("left queries unanswered") != std::string::npos);
    }
    if (st.anyHitQueries > 0 || threw) {  // a scene with any-hit queries must be refused
      CHECK(threw);
      return;
    }
  }
  FAIL("no scene had any-hit queries");
}

TEST_CASE("a cancel during a cast stops the blocking stage") {
  std::mt19937_64 rng(21);
  PreparedScene ps = randomPrepared(rng, 1);
  for (int s = 2; ps.as.parts.size() < 4; ++s) ps = randomPrepared(rng, s);
  RecordingTaskContext ctx;
  ProbeCaster caster;
  caster.cancelOnCast = &ctx;
  CHECK_THROWS_AS(cspace::computeBlocking(ps.as, ps.info, ctx, {true, true}, caster), Cancelled);
  CHECK(caster.calls >= 1);
  CHECK(caster.calls <= 2);  // at most the batch in flight when the cancel was seen
}
