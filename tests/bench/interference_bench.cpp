// Interference of plans with the original meshes (SPEC §3.2), before and after the tolerance τ:
// for a model, preprocess (CPU reference) and plan every movable part required on its own, then
// count solved plans, steps, and the largest interference of each plan's steps. Prints one
// Markdown row per model for tests/bench/RESULTS.md.
//
//   --tolerance off   "before": the thesis's shrinking (σ·diagonal alone), the plain planner
//                     (interference measured, not enforced)
//   (default)         "after": τ = the default (or --tolerance T), shrinking bounded by τ/2, steps
//                     over τ infeasible (planWithinTolerance)
// Plans over τ are counted against the default τ of the model in both modes, so the rows compare.
//
// Usage: interference_bench [--tolerance T|off] [--max-parts N] (--sample NAME | --model PATH)...
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/task.h"
#include "engine/io/load.h"
#include "engine/plan/tolerant_plan.h"
#include "engine/preprocess/pipeline.h"
#include "samples/builders/samples.h"

using namespace dismantle;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point a) { return std::chrono::duration<double>(Clock::now() - a).count(); }

void runCase(const std::string& label, const Assembly& as, double tolerance, int maxParts) {
  PreprocessParams params;
  params.backend = "cpu";
  params.tolerance = tolerance;
  const auto t0 = Clock::now();
  NullTaskContext ctx;
  const StaticInfo info = preprocess(as, params, ctx, "bench:" + label);
  const double prep = seconds(t0);
  const bool off = params.toleranceOff();
  const double tauDefault = kDefaultToleranceOfL * as.diameter;
  const InterferenceMeter meter(as, info);
  const auto t1 = Clock::now();
  int planned = 0, solved = 0, over = 0, added = 0;
  std::size_t steps = 0, maxSteps = 0;
  StepInterference worst;
  for (const Part& part : as.parts) {
    if (info.fixed[part.index] || (maxParts > 0 && planned >= maxParts)) continue;
    ++planned;
    Planner p(as, info);
    p.setRequired(p.tree().leafOf(part.index), true);
    CheckedInfo checked(info);
    const TolerantPlan t = planWithinTolerance(p, checked, meter, off ? 1 : 32);
    added += static_cast<int>(t.added.size());
    const PlanResult& plan = p.plan();
    if (!plan.solved) continue;
    ++solved;
    steps += plan.sequence.size();
    maxSteps = std::max(maxSteps, plan.sequence.size());
    double planWorst = 0;
    for (const StepInterference& x : t.interference) {
      planWorst = std::max(planWorst, x.depth);
      if (x.depth > worst.depth) worst = x;
    }
    over += planWorst > tauDefault;
  }
  const double plan = seconds(t1);
  const std::string pair = worst.withPart < 0 ? "—" : as.parts[worst.movingPart].name + " into " + as.parts[worst.withPart].name;
  std::printf("| %s | %s | %.4g | %d / %d | %.1f / %zu | %.4g (%s) | %d | %d | %.1f s | %.1f s |\n", label.c_str(),
              off ? "off (σ only)" : "τ", info.params.toleranceFor(as.diameter), solved, planned,
              solved ? double(steps) / solved : 0.0, maxSteps, worst.depth, pair.c_str(), over, added, prep, plan);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  double tolerance = -1;
  int maxParts = 0;
  std::vector<std::pair<std::string, std::string>> cases;  // (kind, name)
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool more = i + 1 < argc;
    if (a == "--tolerance" && more) {
      const std::string v = argv[++i];
      tolerance = v == "off" ? PreprocessParams::kToleranceOff : std::strtod(v.c_str(), nullptr);
    } else if (a == "--max-parts" && more) {
      maxParts = std::atoi(argv[++i]);
    } else if ((a == "--sample" || a == "--model") && more) {
      cases.emplace_back(a, argv[++i]);
    } else {
      std::fprintf(stderr, "usage: %s [--tolerance T|off] [--max-parts N] (--sample NAME | --model PATH)...\n", argv[0]);
      return 2;
    }
  }
  std::printf("| model | shrinking | τ used | solved / planned | steps mean / max | largest interference (pair) | plans over default τ | relations added | preprocess | plan + measure |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& [kind, name] : cases) {
    try {
      if (kind == "--sample") runCase("sample " + name, samples::buildSample(samples::sampleByName(name)), tolerance, maxParts);
      else runCase(name.substr(name.find_last_of('/') + 1), loadAssembly(name), tolerance, maxParts);
    } catch (const std::exception& e) {
      std::printf("| %s | failed: %s |\n", name.c_str(), e.what());
    }
  }
  return 0;
}
