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
#include <set>

#include "engine/core/task.h"
#include "engine/io/load.h"
#include "engine/plan/planner.h"
#include "engine/plan/suggestions.h"
#include "engine/preprocess/cspace/mesh_topology.h"
#include "engine/preprocess/pipeline.h"
#include "relation_check_util.h"
#include "samples/builders/samples.h"
#include "start_sweep_oracle.h"
#include "test_effort.h"

using namespace dismantle;
using namespace dismantle::test;

namespace {

struct ReplayTally {
  int required = 0, solved = 0, diagnosed = 0, steps = 0, dualSteps = 0, collisions = 0, maxSteps = 0;
  int autoFused = 0;  // solved only once the suggested subassemblies were fused (issue 12)
  std::vector<std::string> errors;
};

// The first collision of the plan's sequence, or "".
std::string replay(const Planner& planner, const PlanResult& plan, const std::vector<PlacedShape>& shapes, double eta) {
  const PartitionTree& tree = planner.tree();
  std::set<int> removed;
  for (const SequenceStep& s : plan.sequence) {
    const PartitionNode& x = tree.node(s.partition);
    const std::vector<Vec3> legs = s.action.path(planner.info().delta);
    for (int q : tree.node(x.parent).parts) {
      if (std::binary_search(x.parts.begin(), x.parts.end(), q)) continue;
      if (removed.count(tree.childOfAncestorContaining(x.parent, tree.leafOf(q)))) continue;  // already out
      for (int i : x.parts) {
        Vec3 start = Vec3::Zero();
        for (std::size_t l = 0; l < legs.size(); ++l) {
          const bool last = l + 1 == legs.size();
          if (motionHits(shapes[i], start, shapes[q], legs[l], last ? SweepExtent::Ray : SweepExtent::Segment, eta))
            return planner.assembly().parts[i].name + " (leg " + std::to_string(l) + ") hits " +
                   planner.assembly().parts[q].name;
          start += legs[l];
        }
      }
    }
    removed.insert(s.partition);
  }
  return {};
}

void replayEveryPart(const Assembly& as, const StaticInfo& info, const std::string& label, ReplayTally& t) {
  std::vector<PlacedShape> shapes;
  std::vector<bool> solid(as.groups.size());
  for (std::size_t g = 0; g < as.groups.size(); ++g) solid[g] = cspace::buildTopology(info.shrunkShapes[g]).cullable;
  for (const Part& p : as.parts) shapes.push_back(placeShape(info.shrunkShapes[p.group], p.offset, solid[p.group]));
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

StaticInfo preprocessDefault(const Assembly& as, const std::string& name) {
  PreprocessParams params;
  params.backend = "cpu";
  NullTaskContext ctx;
  return preprocess(as, params, ctx, "test:" + name);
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
