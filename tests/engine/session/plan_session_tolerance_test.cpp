// The workbench's plan is the plan the real parts allow (issue 20): the plan session makes steps
// over the tolerance infeasible exactly as `dismantle plan` does (planWithinTolerance), so the
// Plan panel, the explosion, the animation and `render` never show a step through metal as done.
// The press with the thesis's unbounded shrinking has relations that let a column pass the
// crosshead 5 mm deep; with τ at its default on that information the session must plan around it.
#include <doctest/doctest.h>

#include <memory>

#include "engine/preprocess/pipeline.h"
#include "samples/builders/samples.h"
#include "engine/session/plan_session.h"

using namespace dismantle;

namespace {

struct ThesisPress {
  std::shared_ptr<const Assembly> as;
  std::shared_ptr<const StaticInfo> info;
};

// The press preprocessed with σ·diagonal shrinking alone (tolerance off), then τ at its default:
// relations that are too permissive for the tolerance the session enforces.
const ThesisPress& thesisPress() {
  static const ThesisPress p = [] {
    // The built sample: its base is fixed, as samples/README.md's plans assume.
    auto as = std::make_shared<Assembly>(samples::buildSample(samples::sampleByName("press")));
    PreprocessParams params;
    params.tolerance = PreprocessParams::kToleranceOff;
    params.backend = "cpu";
    NullTaskContext ctx;
    StaticInfo info = preprocess(*as, params, ctx, "test:thesis-press");
    info.params.tolerance = -1;  // the default τ
    return ThesisPress{as, std::make_shared<const StaticInfo>(std::move(info))};
  }();
  return p;
}

int partition(PlanSession& s, const char* part) { return *s.planner().partitionByPartName(part); }

}  // namespace

TEST_CASE("the plan session plans within the tolerance: relations added, every step feasible, undo kept") {
  const ThesisPress& press = thesisPress();
  PlanSession s(press.as, press.info);
  const double tau = s.meter().tolerance();
  CHECK(tau == doctest::Approx(kDefaultToleranceOfL * press.as->diameter));
  s.planner().setRequired(partition(s, "platen"), true);
  const PlanResult& plan = s.plan();
  REQUIRE(plan.solved);
  CHECK(s.toleranceRelations() > 0);
  CHECK(s.stepsOverTolerance() == 0);
  REQUIRE(s.interference().size() == plan.sequence.size());
  for (const StepInterference& x : s.interference()) CHECK(x.depth <= tau);
  // The preprocessed information itself is untouched; the planner plans on the checked copy.
  CHECK(&s.planner().info() != press.info.get());
  CHECK(&s.info() == press.info.get());

  // An edit replans on the checked relations: no new relation is needed to plan the same again.
  const std::size_t added = s.toleranceRelations();
  s.planner().setRequired(partition(s, "crosshead"), true);
  CHECK(s.plan().solved);
  CHECK(s.stepsOverTolerance() == 0);
  REQUIRE(s.planner().undo());
  CHECK(s.plan().solved);
  CHECK(s.toleranceRelations() == added);
  REQUIRE(s.planner().undo());  // the first edit too survived the rebase
  CHECK_FALSE(s.planner().tree().node(partition(s, "platen")).required);
}

TEST_CASE("tolerance off: the plan session reports the interference and adds nothing") {
  const ThesisPress& press = thesisPress();
  auto off = std::make_shared<StaticInfo>(*press.info);
  off->params.tolerance = PreprocessParams::kToleranceOff;
  PlanSession s(press.as, off);
  s.planner().setRequired(partition(s, "platen"), true);
  REQUIRE(s.plan().solved);
  CHECK(s.toleranceRelations() == 0);
  CHECK(s.stepsOverTolerance() == 0);  // nothing is over an infinite tolerance
  double worst = 0;
  for (const StepInterference& x : s.interference()) worst = std::max(worst, x.depth);
  CHECK(worst > 4.0);  // the column through the crosshead, about 5 mm deep
  // What the animation view says for a phase: the deepest step among its actors.
  std::vector<int> all;
  for (const SequenceStep& st : s.plan().sequence) all.push_back(st.partition);
  CHECK(s.deepestInterference(all).depth == worst);
  CHECK(s.deepestInterference({}).depth == 0.0);
  const StepInterference column = s.deepestInterference(all);
  CHECK(column.withPart >= 0);
}
