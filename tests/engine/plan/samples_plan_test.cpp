// End to end on every committed sample: preprocess (CPU reference, default parameters), then plan
// with each movable part required on its own (every solved plan is replayed by
// tests/engine/blocking/plan_replay_test.cpp, with the start of each leg counted). Plus the press's
// known answer from samples/README.md and replanning through edits.
#include <doctest/doctest.h>

#include <map>
#include <memory>
#include <set>

#include "engine/core/task.h"
#include "engine/plan/planner.h"
#include "engine/plan/suggestions.h"
#include "engine/preprocess/pipeline.h"
#include "samples/builders/samples.h"
#include "sample_prep_util.h"
#include "scene_util.h"

using namespace dismantle;
using namespace dismantle::test;

namespace {

using Prepared = PreparedSample;

const Prepared& prepared(const std::string& name) { return preparedSample(name); }

std::string names(const Planner& p, int x) {
  std::string s;
  for (int q : p.tree().node(x).parts) s += (s.empty() ? "" : "+") + p.assembly().parts[q].name;
  return s;
}

}  // namespace

TEST_CASE("every part of every sample is planned alone, fused_pair and trapped_key only with the suggested fusions") {
  for (const samples::SampleSpec& spec : samples::allSamples()) {
    const Prepared& s = prepared(spec.name);
    // Fig. 3.5 and issue 12's fallback: nothing comes out on its own there.
    const bool needsFusion = spec.name == "fused_pair" || spec.name == "trapped_key";
    int solved = 0, fusedSolved = 0;
    for (const Part& part : s.as.parts) {
      if (s.info.fixed[part.index]) continue;
      Planner p(s.as, s.info);
      int x = p.tree().leafOf(part.index);
      p.setRequired(x, true);
      const PlanResult& r = p.plan();
      if (!r.solved) {
        CHECK_FALSE(r.problems.empty());
        if (!needsFusion) continue;
        // The suggestions alone solve it (plan_replay_test replays these plans too).
        CHECK_FALSE(fuseSuggestions(p).empty());
        CHECK_MESSAGE(p.plan().solved, spec.name << ": " << part.name);
        CHECK(replayCollision(p, p.plan()).empty());
        fusedSolved += p.plan().solved;
        continue;
      }
      ++solved;
      // The replay of every such plan (each leg, its start counted) is plan_replay_test.cpp's
      // "every plan of every sample replays ..."; here: the pruned sequence and the known answers.
      CHECK(r.sequence.size() <= r.peeledCount());
    }
    if (needsFusion) {
      CHECK(solved == 0);
      CHECK(fusedSolved > 0);
    } else {
      CHECK_MESSAGE(solved > 0, spec.name);
    }
    MESSAGE(spec.name << ": " << solved << " of " << s.as.parts.size() << " parts removable on their own, "
                      << fusedSolved << " with the suggested fusions");
  }
}

TEST_CASE("replanning on the samples: one planner through many edits equals fresh plans, plans replay") {
  for (const samples::SampleSpec& spec : samples::allSamples()) {
    const Prepared& s = prepared(spec.name);
    Planner p(s.as, s.info);
    int plans = 0, replayed = 0;
    for (const Part& part : s.as.parts) {
      if (s.info.fixed[part.index]) continue;
      const int x = p.tree().leafOf(part.index);
      p.setRequired(x, true);
      const PlanResult& r = p.plan();
      ++plans;
      replayed += p.lastPlanStats().replayed;
      REQUIRE_MESSAGE(r == p.planState(p.state()), spec.name << " require " << part.name);
      if (r.solved && part.index % 3 == 0)
        CHECK_MESSAGE(replayCollision(p, r).empty(), spec.name << " require " << part.name << ": " << replayCollision(p, r));
      // Designate what planning chose for the last step (it must stay solved), then drop the part
      // again every other time, so required sets grow and shrink.
      if (r.solved && !r.sequence.empty() && r.sequence.back().action.type != ActionType::Extended) {
        const SequenceStep& last = r.sequence.back();
        Designation d{last.action.key, std::nullopt, std::nullopt};
        if (last.action.type == ActionType::Singular) d.sample = last.action.sample;
        else d.stop = last.action.stop;
        const int who = last.partition;
        p.designate(who, d);
        CHECK(p.plan().solved);
        CHECK(p.plan() == p.planState(p.state()));
        p.clearDesignation(who);
      }
      if (part.index % 2) p.setRequired(x, false);
    }
    CHECK(replayed >= plans - 1);
  }
}

// samples/README.md states this for the original meshes. Shrinking is bounded by τ/2 per part
// (SPEC §3.2), so the columns' r15 shoulders keep them from passing the crosshead's r10 holes
// (with the thesis's σ = 0.02 of each part's diagonal alone they shrank by up to 4.8 mm and did).
TEST_CASE("press: --require platen removes the chain above it and nothing else") {
  const Prepared& s = prepared("press");
  Planner p(s.as, s.info);
  p.setRequired(*p.partitionByPartName("platen"), true);
  const PlanResult& r = p.plan();
  REQUIRE(r.solved);
  std::multiset<std::string> got;
  for (const SequenceStep& st : r.sequence) {
    std::string n = names(p, st.partition);
    got.insert(n.substr(0, n.find('#')));
  }
  const std::multiset<std::string> expected{"handle_arm", "handle_arm", "handle_hub", "column_nut", "column_nut", "washer",
                                            "washer",     "spindle_nut", "spindle",   "crosshead",  "platen"};
  CHECK(got == expected);
  CHECK(names(p, r.sequence.back().partition) == "platen");
  CHECK(r.sequence.back().action.dir.isApprox(Vec3::UnitZ()));
  CHECK(replayCollision(p, r).empty());
}

TEST_CASE("press: the anvil screws come out with a dual motion D(+z, ±y)") {
  const Prepared& s = prepared("press");
  Planner p(s.as, s.info);
  const int screw = *p.partitionByPartName("anvil_screw");
  p.setRequired(screw, true);
  const PlanResult& r = p.plan();
  REQUIRE(r.solved);
  const ChosenAction& a = r.sequence.back().action;
  CHECK(a.type == ActionType::Dual);
  CHECK(a.primary.isApprox(Vec3::UnitZ()));
  CHECK(std::abs(a.secondary.y()) == doctest::Approx(1.0));
  CHECK(replayCollision(p, r).empty());
}

// Issue 17 (samples/README.md): the rocker arm cannot leave its shaft; required, the plan takes the
// shaft set out in one step after the clamps, the cap and the cover, and that replays.
TEST_CASE("rocker_cover: --require rocker_arm removes the unity of arm, shaft and spacer as one step") {
  const Prepared& s = prepared("rocker_cover");
  std::set<std::pair<int, int>> unities(s.info.unities.begin(), s.info.unities.end());
  const int shaft = *s.as.findPart("rocker_shaft"), arm = *s.as.findPart("rocker_arm"), spacer = *s.as.findPart("spacer");
  CHECK(unities.count({std::min(shaft, arm), std::max(shaft, arm)}));
  CHECK(unities.count({std::min(shaft, spacer), std::max(shaft, spacer)}));
  for (const char* required : {"rocker_arm", "spacer", "rocker_shaft"}) {
    CAPTURE(required);
    Planner p(s.as, s.info);
    p.setRequired(*p.partitionByPartName(required), true);
    const PlanResult& r = p.plan();
    REQUIRE(r.solved);
    REQUIRE(r.inseparable.size() == 1);
    REQUIRE_FALSE(r.sequence.empty());
    const SequenceStep& last = r.sequence.back();
    CHECK(last.partition == r.inseparable[0].target);
    CHECK(names(p, last.partition) == "rocker_shaft+rocker_arm+spacer");
    CHECK(last.action.type == ActionType::Singular);  // +z, or sliding off the pedestals along ±y
    std::multiset<std::string> before;
    for (std::size_t k = 0; k + 1 < r.sequence.size(); ++k) before.insert(names(p, r.sequence[k].partition));
    CHECK(before == std::multiset<std::string>{"clamp_left", "clamp_right", "oil_cap", "cover"});
    CHECK(replayCollision(p, r).empty());
  }
}
