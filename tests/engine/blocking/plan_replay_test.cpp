// Issues 18 and 19: every part of every sample and small data model required on its own, with
// the default parameters; each solved plan is replayed on the shrunk meshes with the start of
// every leg counted (start_sweep_oracle.h: contact or overlap where a leg begins, then the exact
// sweep) — a dual step's primary leg as a bounded sweep, its secondary leg and every last leg to
// infinity — against the parts present at that step. Unsolved plans must say why (problems);
// their suggested subassemblies are fused (issue 12) and a plan solved so is replayed as well.
// DISMANTLE_REPLAY_MODELS=all adds 2CylinderEngine and the beam assembly (minutes; the long form
// in tests/bench/RESULTS.md).
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdlib>

#include "engine/io/load.h"
#include "engine/plan/planner.h"
#include "engine/plan/suggestions.h"
#include "plan_replay_util.h"
#include "relation_check_util.h"
#include "samples/builders/samples.h"
#include "test_effort.h"

using namespace dismantle;
using namespace dismantle::test;

namespace {

struct ReplayTally {
  int required = 0, solved = 0, diagnosed = 0, steps = 0, dualSteps = 0, collisions = 0, maxSteps = 0;
  int autoFused = 0;  // solved only once the suggested subassemblies were fused (issue 12)
  std::vector<std::string> errors;
};

void replayEveryPart(const Assembly& as, const StaticInfo& info, const std::string& label, ReplayTally& t) {
  const std::vector<PlacedShape> shapes = placedShrunkShapes(as, info);
  // Short form: about eight required parts per model, spread over it.
  const std::size_t every = shortTests() ? std::max<std::size_t>(1, as.parts.size() / 8) : 1;
  for (const Part& part : as.parts) {
    if (info.fixed[part.index] || part.index % every != 0) continue;
    Planner p(as, info);
    p.setRequired(p.tree().leafOf(part.index), true);
    ++t.required;
    if (!p.plan().solved) {
      const PlanResult& r = p.plan();
      t.diagnosed += !r.problems.empty();
      if (r.problems.empty()) t.errors.push_back(label + ": " + part.name + " unsolved without a diagnosis");
      // Issue 12: fuse what the planner suggests; a plan solved so is replayed like any other
      // (each fused set moves as one step, then its parts come off it in their own steps).
      if (fuseSuggestions(p).empty() || !p.plan().solved) continue;
      ++t.autoFused;
    } else {
      ++t.solved;
    }
    const PlanResult& r = p.plan();
    t.steps += static_cast<int>(r.sequence.size());
    t.maxSteps = std::max(t.maxSteps, static_cast<int>(r.sequence.size()));
    for (const SequenceStep& s : r.sequence) t.dualSteps += s.action.type == ActionType::Dual;
    const std::string hit = replay(p, r, shapes, 1e-9 * info.diameter);
    if (!hit.empty()) {
      ++t.collisions;
      if (t.errors.size() < 12) t.errors.push_back(label + ": require " + part.name + ": " + hit);
    }
  }
}

void report(const ReplayTally& t, const std::string& label) {
  MESSAGE(label << ": " << t.required << " parts required, " << t.solved << " solved alone, " << t.autoFused
                << " more with the suggested fusions (" << t.steps << " steps, " << t.dualSteps << " dual, longest "
                << t.maxSteps << "), " << t.diagnosed << " diagnosed, "
                << t.diagnosed - t.autoFused << " still stuck, " << t.collisions << " plans that collide");
  for (const std::string& e : t.errors) MESSAGE(e);
  CHECK(t.collisions == 0);
  CHECK(t.solved + t.diagnosed == t.required);
  CHECK(t.autoFused <= t.diagnosed);
}

}  // namespace

TEST_CASE("every plan of every sample replays on the shrunk meshes with the start of each leg counted") {
  int dual = 0;
  for (const samples::SampleSpec& spec : samples::allSamples()) {
    const Assembly as = samples::buildSample(spec);
    ReplayTally t;
    replayEveryPart(as, preprocessDefault(as, spec.name), spec.name, t);
    report(t, spec.name);
    dual += t.dualSteps;
  }
  CHECK(dual > 0);  // dual actions are among the replayed steps
}

TEST_CASE("every plan of the data models replays on the shrunk meshes with the start of each leg counted") {
  const std::string data = testDataDir();
  for (const std::string& m : dataModels("DISMANTLE_REPLAY_MODELS")) {
    const Assembly as = loadAssembly(data + "/" + m);
    ReplayTally t;
    replayEveryPart(as, preprocessDefault(as, m), m, t);
    report(t, m);
  }
}
