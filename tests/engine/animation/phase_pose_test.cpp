// The animation view's phase model (thesis §4.2.5) on real plans of the samples: one phase per
// animation phase of the plan, its actors moving along paths that start at their initial place,
// are continuous, end where the phase preview shows them (clear of what remains), and for a dual
// action rest at the chosen stop before they turn; parts removed earlier are not drawn.
#include "engine/animation/phase_pose.h"

#include <doctest/doctest.h>

#include <map>
#include <memory>

#include "engine/core/task.h"
#include "engine/plan/planner.h"
#include "engine/preprocess/pipeline.h"
#include "samples/builders/samples.h"

using namespace dismantle;

namespace {

struct Prepared {
  Assembly as;
  StaticInfo info;
};

const Prepared& prepared(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Prepared>> cache;
  auto& slot = cache[name];
  if (!slot) {
    slot = std::make_unique<Prepared>();
    slot->as = samples::buildSample(samples::sampleByName(name));
    PreprocessParams params;
    params.backend = "cpu";
    NullTaskContext ctx;
    slot->info = preprocess(slot->as, params, ctx, "sample:" + name);
  }
  return *slot;
}

struct Planned {
  const Prepared* s = nullptr;
  std::unique_ptr<Planner> planner;
  std::vector<AnimationPhase> phases;
};

Planned planFor(const std::string& sample, const std::string& required) {
  Planned p;
  p.s = &prepared(sample);
  p.planner = std::make_unique<Planner>(p.s->as, p.s->info);
  p.planner->setRequired(p.planner->tree().leafOf(*p.s->as.findPart(required)), true);
  REQUIRE(p.planner->plan().solved);
  PhaseModelInput in;
  in.plan = &p.planner->plan();
  in.tree = &p.planner->tree();
  in.assembly = &p.s->as;
  in.delta = p.s->info.delta;
  p.phases = buildPhases(in);
  return p;
}

// Every path: zero at t = 0, no jump between nearby times, at its end from the end of its time on.
void checkPaths(const Planned& p) {
  const double L = p.s->as.diameter;
  for (const AnimationPhase& ph : p.phases)
    for (const PhaseActor& a : ph.actors) {
      const AnimationPath& path = a.path;
      REQUIRE(path.duration() > 0);
      CHECK(path.at(0).norm() == 0);
      CHECK((path.at(path.duration()) - path.end()).norm() == doctest::Approx(0).epsilon(1e-12));
      CHECK((path.at(path.duration() + 5) - path.end()).norm() == 0);
      // Continuity: smoothstep moves at most 1.5× the mean speed of its segment.
      double maxSpeed = 0;
      for (const PathSegment& s : path.segments())
        maxSpeed = std::max(maxSpeed, 1.5 * (s.to - s.from).norm() / s.duration);
      const double dt = path.duration() / 2000;
      for (int i = 0; i < 2000; ++i)
        REQUIRE((path.at((i + 1) * dt) - path.at(i * dt)).norm() <= maxSpeed * dt * (1 + 1e-9) + 1e-12 * L);
      // It ends clear of what the actor is removed from, and it does leave.
      CHECK_FALSE(a.home.translated(path.end()).overlaps(ph.remainderBox));
      CHECK(path.end().norm() > 0.01 * L);
    }
}

}  // namespace

TEST_CASE("phase model of the press (require platen): phases, roles, previews, paths") {
  const Planned p = planFor("press", "platen");
  const PlanResult& plan = p.planner->plan();
  const Assembly& as = p.s->as;
  REQUIRE(p.phases.size() == plan.phases.size());
  REQUIRE(p.phases.size() >= 2);
  checkPaths(p);
  const int base = *as.findPart("base");
  std::vector<int> removedIn(as.parts.size(), -1);
  for (std::size_t k = 0; k < p.phases.size(); ++k) {
    const AnimationPhase& ph = p.phases[k];
    REQUIRE(ph.actors.size() == plan.phases[k].size());
    for (std::size_t i = 0; i < ph.actors.size(); ++i) {
      CHECK(ph.actors[i].partition == plan.phases[k][i]);
      for (int q : ph.actors[i].parts) {
        CHECK(ph.role[std::size_t(q)] == PhaseRole::Actor);
        removedIn[std::size_t(q)] = int(k);
      }
    }
    CHECK(ph.role[std::size_t(base)] == PhaseRole::Remainder);  // fixed: never removed
    // The preview places every actor part at the end of its path and leaves the rest in place.
    const std::vector<Vec3> preview = previewOffsets(ph);
    for (std::size_t q = 0; q < as.parts.size(); ++q)
      if (ph.role[q] != PhaseRole::Actor) CHECK(preview[q].norm() == 0);
    for (const PhaseActor& a : ph.actors)
      for (int q : a.parts) CHECK(preview[std::size_t(q)] == a.path.end());
    // The camera's points hold each actor's box where it ends.
    const std::vector<Vec3> frame = phaseFramePoints(ph, as);
    for (const PhaseActor& a : ph.actors) {
      const Aabb end = a.home.translated(a.path.end());
      bool found = false;
      for (const Vec3& v : frame) found |= (v - end.hi).norm() < 1e-9;
      CHECK(found);
    }
  }
  // A part removed in phase k is not drawn in later phases.
  for (std::size_t q = 0; q < as.parts.size(); ++q)
    for (int k = removedIn[q] + 1; removedIn[q] >= 0 && k < int(p.phases.size()); ++k)
      CHECK(p.phases[std::size_t(k)].role[q] == PhaseRole::Removed);
  // The platen (required) is removed in the last phase.
  const AnimationPhase& last = p.phases.back();
  CHECK(last.role[std::size_t(*as.findPart("platen"))] == PhaseRole::Actor);
}

TEST_CASE("phase model: a dual action rests at its stop, then turns (dual_bolts, require bolt)") {
  const Planned p = planFor("dual_bolts", "bolt");
  checkPaths(p);
  int duals = 0;
  for (const AnimationPhase& ph : p.phases)
    for (const PhaseActor& a : ph.actors) {
      const SequenceStep* step = nullptr;
      for (const SequenceStep& s : p.planner->plan().sequence)
        if (s.partition == a.partition) step = &s;
      REQUIRE(step != nullptr);
      if (step->action.type != ActionType::Dual) continue;
      ++duals;
      const Vec3 stop = step->action.primary * (step->action.stop * p.s->info.delta);
      const std::vector<Vec3> corners = a.path.corners();
      REQUIRE(corners.size() == 3);  // initial place, the stop, the end
      CHECK((corners[1] - stop).norm() < 1e-9);
      // Three segments: primary motion, rest at the stop, secondary motion.
      REQUIRE(a.path.segments().size() == 3);
      const PathSegment& rest = a.path.segments()[1];
      CHECK(rest.from == rest.to);
      CHECK((a.path.at(rest.start + 0.5 * rest.duration) - stop).norm() < 1e-9);
      // The second leg is along the secondary direction.
      const Vec3 leg = corners[2] - corners[1];
      CHECK(leg.normalized().dot(step->action.secondary) == doctest::Approx(1));
    }
  CHECK(duals >= 1);
}
