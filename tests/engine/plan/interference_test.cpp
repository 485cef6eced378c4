// Plan steps measured on the original meshes (SPEC §3.2): the press's columns through the
// crosshead are caught and refused, the threaded bolt's nut keeps its thread-depth interference.
#include <doctest/doctest.h>

#include <set>

#include "engine/plan/tolerant_plan.h"
#include "sample_prep_util.h"
#include "scene_util.h"

using namespace dismantle;
using namespace dismantle::test;

namespace {

std::string baseName(const Assembly& as, int part) {
  const std::string& n = as.parts[part].name;
  return n.substr(0, n.find('#'));
}

std::multiset<std::string> stepNames(const Planner& p, const PlanResult& r) {
  std::multiset<std::string> got;
  for (const SequenceStep& st : r.sequence)
    for (int q : p.tree().node(st.partition).parts) got.insert(baseName(p.assembly(), q));
  return got;
}

PreprocessParams thesisShrinking() {
  PreprocessParams p;
  p.tolerance = PreprocessParams::kToleranceOff;  // σ·diagonal alone, as before τ existed
  return p;
}

}  // namespace

TEST_CASE("press, thesis shrinking: the plan pulls a column through the crosshead, 5 mm deep") {
  const PreparedSample& s = preparedSample("press", thesisShrinking());
  Planner p(s.as, s.info);
  p.setRequired(*p.partitionByPartName("platen"), true);
  const PlanResult& r = p.plan();
  REQUIRE(r.solved);
  const InterferenceMeter meter(s.as, s.info);
  CHECK(std::isinf(meter.tolerance()));
  const auto steps = meter.measurePlan(r, p.tree());
  REQUIRE(steps.size() == r.sequence.size());
  StepInterference worst;
  for (const StepInterference& x : steps)
    if (x.depth > worst.depth) worst = x;
  // r15 shoulder in an r10 hole: 5 deep, measured at most one precision (or 1/16 of it) below.
  CHECK(worst.depth <= 5.0 + 0.01);  // coordinates are snapped to 1/1024
  CHECK(worst.depth >= 5.0 - std::max(meter.precision(), 5.0 / 16) - 1e-9);
  const std::set<std::string> pair{baseName(s.as, worst.movingPart), baseName(s.as, worst.withPart)};
  CHECK(pair == std::set<std::string>{"column", "crosshead"});
  CHECK(interferenceText(worst, s.as).find("crosshead") != std::string::npos);

  SUBCASE("with τ enforced on the same information, the loop adds relations and finds the real plan") {
    const InterferenceMeter strict(s.as, s.info, kDefaultToleranceOfL * s.as.diameter);
    CheckedInfo info(s.info);
    const TolerantPlan t = planWithinTolerance(p, info, strict);
    CHECK(p.plan().solved);
    CHECK_FALSE(t.added.empty());
    CHECK(info.changed());
    CHECK(&p.info() == &info.current());
    CHECK(t.overTolerance.empty());
    REQUIRE(t.interference.size() == p.plan().sequence.size());
    for (const StepInterference& x : t.interference) CHECK(x.depth <= strict.tolerance());
    // The edits made before the relations were added stay undoable (Planner::rebase).
    CHECK(p.canUndo());
    REQUIRE(p.undo());
    CHECK_FALSE(p.tree().node(*p.partitionByPartName("platen")).required);
  }
}

TEST_CASE("press, defaults: the README's plan for the platen, every step within τ on the originals") {
  const PreparedSample& s = preparedSample("press");
  Planner p(s.as, s.info);
  p.setRequired(*p.partitionByPartName("platen"), true);
  const PlanResult& r = p.plan();
  REQUIRE(r.solved);
  const std::multiset<std::string> expected{"handle_arm", "handle_arm", "handle_hub", "column_nut", "column_nut", "washer",
                                            "washer",     "spindle_nut", "spindle",   "crosshead",  "platen"};
  CHECK(stepNames(p, r) == expected);
  const InterferenceMeter meter(s.as, s.info);
  CHECK(meter.tolerance() == doctest::Approx(kDefaultToleranceOfL * s.as.diameter));
  const auto steps = meter.measurePlan(r, p.tree());
  for (std::size_t i = 0; i < steps.size(); ++i) {
    CAPTURE(i);
    CHECK(steps[i].depth <= meter.tolerance());
  }
  // The tolerant planner has nothing to add: bounded shrinking already keeps the relations right.
  const PlanResult before = r;
  CheckedInfo info(s.info);
  const TolerantPlan t = planWithinTolerance(p, info, meter);
  CHECK(t.added.empty());
  CHECK_FALSE(info.changed());
  CHECK(p.plan() == before);
}

TEST_CASE("threaded bolt, defaults: the nut comes off, interfering by about the thread depth") {
  const PreparedSample& s = preparedSample("threaded_bolt");
  Planner p(s.as, s.info);
  p.setRequired(*p.partitionByPartName("nut"), true);
  const PlanResult& r = p.plan();
  REQUIRE(r.solved);
  const InterferenceMeter meter(s.as, s.info);
  const auto steps = meter.measurePlan(r, p.tree());
  REQUIRE(!steps.empty());
  const StepInterference& x = steps.back();
  // Ridges into ridges: h = 0.2 radially, a little less to the flank (slope <= 0.31).
  CHECK(x.depth <= 0.2 + 1e-9);
  CHECK(x.depth >= 0.2 * 0.95 - meter.precision());
  CHECK(x.depth <= meter.tolerance());
}
