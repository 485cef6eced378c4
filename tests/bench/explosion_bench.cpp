// The explosion layout alone (engine/plan/explosion.h, issue 21 point 9): a grid of unit cubes,
// each its own partition leaving along the axis of its nearest grid face, in dependency layers by
// shell (the centre cube is layer 0, removed last; the outer shell is the top layer), or all in
// one layer (the 3D rule's worst case: each box is checked against the layer's others). Times the
// 3D rule (the thesis's with the own-breadth gap; no view) and the rule with screen separation
// for an oblique view, in its parallel projection and with a perspective camera's spread, and
// counts the cube pairs each leaves covering one another in the parallel projection.
//   ./build-explode/tests/explosion_bench [N ...]     (grid sides; default 10 20)
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

#include "engine/plan/explosion.h"

using namespace dismantle;

namespace {

struct GridProblem {
  PlanResult plan;
  ExplosionInput in;
};

GridProblem grid(int n, bool oneLayer) {
  GridProblem p;
  const int count = n * n * n;
  const double pitch = 1.25;  // cube side 1, gaps of 0.25
  p.in.partCount = count;
  const int shells = (n + 1) / 2;
  p.plan.layers.assign(oneLayer ? 1 : std::size_t(shells), {});
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int q = i + n * (j + n * k), x = q + 1;  // partition ids: 1 + part index
        const Vec3 lo(i * pitch, j * pitch, k * pitch);
        const Aabb box{lo, lo + Vec3::Ones()};
        p.in.partBoxes.push_back(box);
        p.in.boxes[x] = box;
        p.in.parts[x] = {q};
        p.in.bb0.extend(box);
        // Out through the nearest face of the grid; the shell is the distance to it.
        const std::array<int, 3> c{i, j, k};
        int axis = 0, sign = 1, shell = n;
        for (int a = 0; a < 3; ++a) {
          if (c[a] < shell) shell = c[a], axis = a, sign = -1;
          if (n - 1 - c[a] < shell) shell = n - 1 - c[a], axis = a, sign = 1;
        }
        SequenceStep s;
        s.partition = x;
        s.layer = oneLayer ? 0 : shells - 1 - shell;
        s.phase = shell;
        s.action.type = ActionType::Singular;
        s.action.sampleDir = s.action.dir = sign * Vec3::Unit(axis);
        p.plan.sequence.push_back(s);
        p.plan.layers[std::size_t(s.layer)].push_back(x);
      }
  p.plan.solved = true;
  p.in.plan = &p.plan;
  p.in.diameter = p.in.bb0.diagonal();
  p.in.delta = p.in.diameter / 255;
  return p;
}

double medianMs(const ExplosionInput& in, const ExplosionParams& params, ExplosionLayout& out) {
  std::vector<double> ms;
  for (int r = 0; r < 5; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    out = layoutExplosion(in, params);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[2];
}

// Pairs of cubes whose projected boxes overlap where they are drawn.
long screenOverlaps(const GridProblem& p, const ExplosionLayout& lay, const ExplosionView& v) {
  std::vector<Aabb> rects;
  for (int q = 0; q < p.in.partCount; ++q)
    rects.push_back(screenRect(p.in.partBoxes[std::size_t(q)].translated(lay.partOffset[std::size_t(q)]), v));
  long n = 0;
  for (std::size_t a = 0; a < rects.size(); ++a)
    for (std::size_t b = a + 1; b < rects.size(); ++b)
      n += rects[a].lo.x() < rects[b].hi.x() && rects[b].lo.x() < rects[a].hi.x() && rects[a].lo.y() < rects[b].hi.y() &&
           rects[b].lo.y() < rects[a].hi.y();
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sides;
  for (int a = 1; a < argc; ++a) sides.push_back(std::atoi(argv[a]));
  if (sides.empty()) sides = {10, 20};
  const Vec3 forward = Vec3(-0.55, -0.65, -0.52).normalized();
  const Vec3 right = forward.cross(Vec3::UnitZ()).normalized();
  const ExplosionView view{right, right.cross(forward)};
  // As the render camera sees it (explosion_screen.h): 35° field of view, views up to 2:1.
  const ExplosionView perspective{right, right.cross(forward), 0.63, 0.315};
  std::printf("| partitions | layers | 3D rule ms (no view) | screen, parallel ms | screen, perspective ms | "
              "exploded extent / L (3D, parallel, perspective) | "
              "pairs covering one another in the parallel projection (3D, parallel, perspective) |\n"
              "|---|---|---|---|---|---|---|\n");
  for (int n : sides)
    for (bool oneLayer : {false, true}) {
      const GridProblem p = grid(n, oneLayer);
      ExplosionParams plain, screen, persp;
      screen.view = view;
      persp.view = perspective;
      ExplosionLayout a, b, c;
      const double ta = medianMs(p.in, plain, a), tb = medianMs(p.in, screen, b), tc = medianMs(p.in, persp, c);
      const double L = p.in.diameter;
      std::printf("| %d | %zu | %.2f | %.2f | %.2f | %.1f, %.1f, %.1f | %ld, %ld, %ld |\n", n * n * n, p.plan.layers.size(), ta,
                  tb, tc, a.bounds.diagonal() / L, b.bounds.diagonal() / L, c.bounds.diagonal() / L,
                  screenOverlaps(p, a, view), screenOverlaps(p, b, view), screenOverlaps(p, c, view));
      std::fflush(stdout);
    }
}
