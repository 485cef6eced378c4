// Replanning speed (SPEC §7: ≤ 5 ms at 512 parts, ≤ 100 ms at 10,000 parts) and explosion layout
// time, on synthetic static information of grid-packed parts (the synthetic engine sample cannot
// be preprocessed yet). Prints a Markdown table for tests/bench/RESULTS.md.
//
// Scene: nx·ny·nz unit cells, each a 0.8-cube (gap 0.2); the bottom layer is fixed. Every movable
// part has 6 singular actions (world axes, res = 5) and 24 dual actions (world pairs, n = 255
// stops): singular blockers are the cells of its column (full masks) plus the far cells of the
// neighbouring columns (edge samples only, as a 2° frustum would graze them); dual primary
// blockers are the cells along the primary column with f = ⌈t*/Δ⌉; secondary blockers are the
// cells of the secondary columns of the first three rows along the primary direction, each with
// the stops at which the shifted part overlaps that row.
//
// Each replan is Planner::plan(), which replays the previous plan's peel where the edit cannot
// have changed it; "evaluations" counts the partition evaluations of that peel (a fresh plan of
// the same state needs about as many as the first plan). With --verify K, every K-th replan is
// compared with a fresh plan of the same state (Planner::planState) and mismatches are counted.
//
// PLAN_BENCH_TRACE=1 prints each replan's edit kind, time and evaluations on stderr.
//
// Usage: plan_bench [--verify K] [nx ny nz edits] ... (default: the 512 and 10,000 part rows)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/plan/planner.h"

using namespace dismantle;
using Clock = std::chrono::steady_clock;

namespace {

Mesh cube(double h) {
  Mesh m;
  for (int k = 0; k < 8; ++k) m.vertices.emplace_back((k & 1) ? h : -h, (k & 2) ? h : -h, (k & 4) ? h : -h);
  const int f[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (auto& q : f) {
    m.triangles.push_back({std::uint32_t(q[0]), std::uint32_t(q[1]), std::uint32_t(q[2])});
    m.triangles.push_back({std::uint32_t(q[0]), std::uint32_t(q[2]), std::uint32_t(q[3])});
  }
  return m;
}

struct Grid {
  int nx, ny, nz;
  int id(int x, int y, int z) const { return (z * ny + y) * nx + x; }
  bool inside(int x, int y, int z) const { return x >= 0 && y >= 0 && z >= 0 && x < nx && y < ny && z < nz; }
};

struct Scene {
  Assembly as;
  StaticInfo info;
  std::size_t relations = 0;
};

Scene makeScene(int nx, int ny, int nz) {
  Grid g{nx, ny, nz};
  std::vector<RawPart> raw;
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x)
        raw.push_back({"c" + std::to_string(x) + "_" + std::to_string(y) + "_" + std::to_string(z), cube(0.4), Mat3::Identity(),
                       Vec3(x, y, z)});
  Scene s{buildAssembly(std::move(raw), "synthetic-grid", "memory"), {}};
  StaticInfo& info = s.info;
  const int n = nx * ny * nz;
  info.params.res = 5;
  info.params.stops = 255;
  info.diameter = s.as.diameter;
  info.delta = info.diameter / info.params.stops;
  info.fixed.assign(n, false);
  info.separator.assign(n, false);
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) info.fixed[g.id(x, y, 0)] = true;
  info.actions.resize(n);
  const int ax[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const SampleMask edge = 0x1F;  // one row of the 5×5 frustum
  const double d = info.delta;
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        const int i = g.id(x, y, z);
        if (info.fixed[i]) continue;
        PartActions& pa = info.actions[i];
        for (int a = 0; a < 6; ++a) {
          SingularAction sa{Vec3(ax[a][0], ax[a][1], ax[a][2]), {}};
          // perpendicular neighbour offset for the grazed column
          const int ox = ax[a][0] == 0 ? 1 : 0, oy = ax[a][0] != 0 ? 1 : 0;
          for (int m = 1;; ++m) {
            const int cx = x + m * ax[a][0], cy = y + m * ax[a][1], cz = z + m * ax[a][2];
            if (!g.inside(cx, cy, cz)) break;
            sa.blockers.push_back({g.id(cx, cy, cz), fullMask(5)});
            if (m >= 8 && g.inside(cx + ox, cy + oy, cz)) sa.blockers.push_back({g.id(cx + ox, cy + oy, cz), edge});
          }
          std::sort(sa.blockers.begin(), sa.blockers.end(), [](auto& l, auto& r) { return l.part < r.part; });
          pa.singular.push_back(sa);
        }
        for (int p = 0; p < 6; ++p)
          for (int q = 0; q < 6; ++q) {
            if (ax[p][0] * ax[q][0] + ax[p][1] * ax[q][1] + ax[p][2] * ax[q][2] != 0) continue;
            DualAction da{Vec3(ax[p][0], ax[p][1], ax[p][2]), Vec3(ax[q][0], ax[q][1], ax[q][2]), {}, {}};
            for (int m = 1;; ++m) {
              const int cx = x + m * ax[p][0], cy = y + m * ax[p][1], cz = z + m * ax[p][2];
              if (!g.inside(cx, cy, cz)) break;
              da.primaryBlockers.push_back({g.id(cx, cy, cz), std::max(1, static_cast<int>(std::ceil((m - 0.8) / d)))});
            }
            for (int row = 0; row < 3; ++row) {
              const int lo = row == 0 ? 0 : static_cast<int>(std::ceil((row - 0.8) / d));
              const int hi = std::min(info.params.stops - 1, static_cast<int>(std::floor((row + 0.8) / d)));
              if (lo > hi) continue;
              for (int j = 1;; ++j) {
                const int cx = x + row * ax[p][0] + j * ax[q][0], cy = y + row * ax[p][1] + j * ax[q][1],
                          cz = z + row * ax[p][2] + j * ax[q][2];
                if (!g.inside(cx, cy, cz)) break;
                da.secondaryBlockers.push_back({g.id(cx, cy, cz), {{lo, hi}}});
              }
            }
            auto byPart = [](auto& l, auto& r) { return l.part < r.part; };
            std::sort(da.primaryBlockers.begin(), da.primaryBlockers.end(), byPart);
            std::sort(da.secondaryBlockers.begin(), da.secondaryBlockers.end(), byPart);
            s.relations += da.primaryBlockers.size() + da.secondaryBlockers.size();
            pa.dual.push_back(da);
          }
        for (const auto& sa : pa.singular) s.relations += sa.blockers.size();
      }
  return s;
}

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5))];
}

void row(int nx, int ny, int nz, int edits, int verifyEvery) {
  const auto t0 = Clock::now();
  Scene s = makeScene(nx, ny, nz);
  const auto t1 = Clock::now();
  Planner planner(s.as, s.info);
  const auto t2 = Clock::now();
  const int n = nx * ny * nz;
  Grid g{nx, ny, nz};
  std::mt19937 rng(1);
  // One required part deep inside, so peeling has to work through many layers.
  planner.setRequired(planner.tree().leafOf(g.id(nx / 2, ny / 2, nz / 2)), true);
  const auto t3 = Clock::now();
  const PlanResult first = planner.plan();
  const auto t4 = Clock::now();
  const std::size_t firstEvaluations = planner.lastPlanStats().evaluations;
  std::vector<double> replan, freshTimes, stuckReplan;  // stuckReplan: unsolved plans, suggestions included
  std::size_t suggestions = 0;
  std::size_t peeled = 0, steps = 0, solved = 0, evaluations = 0, verified = 0, mismatches = 0;
  for (int e = 0; e < edits; ++e) {
    const int part = g.id(1 + rng() % (nx - 2), 1 + rng() % (ny - 2), 1 + rng() % (nz - 1));
    const int leaf = planner.tree().leafOf(part);
    try {
      switch (e % 4) {
        case 0: planner.setRequired(leaf, !planner.tree().node(leaf).required); break;
        case 1: {
          const auto keys = planner.actionsOf(leaf);
          if (!keys.empty()) planner.designate(leaf, Designation{keys[rng() % keys.size()], std::nullopt, std::nullopt});
          break;
        }
        case 2: {
          const int other = planner.tree().leafOf(part + 1 < n ? part + 1 : part - 1);
          if (planner.tree().node(leaf).parent == planner.tree().node(other).parent) planner.fuse({leaf, other});
          break;
        }
        default: planner.undo(); break;
      }
    } catch (const Error&) {
    }
    const auto a = Clock::now();
    const PlanResult& r = planner.plan();
    replan.push_back(ms(Clock::now() - a));
    if (!r.solved) {
      stuckReplan.push_back(replan.back());
      suggestions += r.suggestions.size();
    }
    evaluations += planner.lastPlanStats().evaluations;
    if (std::getenv("PLAN_BENCH_TRACE")) std::fprintf(stderr, "edit %d kind %d: %.2f ms, %zu evaluations, %zu phases\n", e, e % 4, replan.back(), planner.lastPlanStats().evaluations, r.peeling.size());
    if (verifyEvery > 0 && e % verifyEvery == 0) {
      ++verified;
      const auto f0 = Clock::now();
      const PlanResult fresh = planner.planState(planner.state());
      freshTimes.push_back(ms(Clock::now() - f0));
      mismatches += !(fresh == r);
    }
    peeled += r.peeledCount();
    steps += r.sequence.size();
    solved += r.solved;
  }
  // Explosion layout of the first plan's state (median of 5).
  while (planner.undo()) {
  }
  planner.setRequired(planner.tree().leafOf(g.id(nx / 2, ny / 2, nz / 2)), true);
  planner.plan();
  std::vector<double> expl;
  for (int k = 0; k < 5; ++k) {
    const auto a = Clock::now();
    planner.explosion();
    expl.push_back(ms(Clock::now() - a));
  }
  // Everything movable required: the plan keeps every removal, so the explosion lays out all of
  // them (its cost grows with the square of a layer's size).
  ProblemState all = planner.state();
  for (int q = 0; q < n; ++q)
    if (!s.info.fixed[q]) all.tree.node(all.tree.leafOf(q)).required = true;
  planner.setState(all);
  const auto a0 = Clock::now();
  const PlanResult& full = planner.plan();
  const auto a1 = Clock::now();
  planner.explosion();
  const auto a2 = Clock::now();
  char freshText[64] = "";
  if (verified) std::snprintf(freshText, sizeof freshText, " (fresh: median %.2f ms)", percentile(freshTimes, 0.5));
  const std::string verifiedText =
      verified ? std::to_string(verified - mismatches) + " of " + std::to_string(verified) + freshText : "-";
  char stuckText[96] = "-";
  if (!stuckReplan.empty())
    std::snprintf(stuckText, sizeof stuckText, "%.2f / %.2f (%zu plans, %.1f suggestions each)", percentile(stuckReplan, 0.5),
                  percentile(stuckReplan, 1.0), stuckReplan.size(), double(suggestions) / double(stuckReplan.size()));
  std::printf("| %d (%dx%dx%d) | %.1f M | %.0f | %.0f | %.2f (%zu peeled, %zu steps) | %d | %.2f | %.2f | %.2f | %.0f%% | %s | %zu / %zu | %zu / %zu | %s | %.2f | %.0f / %.0f (%zu steps, %zu layers) |\n",
              n, nx, ny, nz, s.relations / 1e6, ms(t1 - t0), ms(t2 - t1), ms(t4 - t3), first.peeledCount(), first.sequence.size(),
              edits, percentile(replan, 0.5), percentile(replan, 0.9), percentile(replan, 1.0), 100.0 * solved / edits, stuckText,
              peeled / edits, steps / edits, evaluations / edits, firstEvaluations,
              verifiedText.c_str(),
              percentile(expl, 0.5), ms(a1 - a0), ms(a2 - a1), full.sequence.size(), full.layers.size());
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  int verifyEvery = 0, k = 1;
  if (argc >= 3 && std::string(argv[1]) == "--verify") {
    verifyEvery = std::max(1, std::atoi(argv[2]));
    k = 3;
  }
  std::printf("| parts | relations | build info ms | load planner ms | first plan ms | edits | replan median ms | p90 | max | solved | unsolved: replan median / max ms (with suggestions) | peeled / steps (mean) | evaluations: replan mean / first plan | equal to fresh plan (its time) | explosion ms | all required: plan / explosion ms |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  if (argc - k >= 4) {
    for (; k + 3 < argc; k += 4)
      row(std::atoi(argv[k]), std::atoi(argv[k + 1]), std::atoi(argv[k + 2]), std::atoi(argv[k + 3]), verifyEvery);
    return 0;
  }
  row(8, 8, 8, 400, verifyEvery);
  row(25, 20, 20, 60, verifyEvery);
  return 0;
}
