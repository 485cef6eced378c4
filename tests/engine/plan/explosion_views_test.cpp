// Screen separation (explosion_screen.h) for the views the workbench and `render` draw besides
// the default one (issue 21 point 9's leftovers): the view presets (front, top, side ...), views
// wider than 2:1 and zoomed-in cameras. A layout made for a view's orientation and aspect keeps
// its moved partitions apart in the picture of every perspective camera of that orientation and
// field of view, framed or closer, panned anywhere (judged on what is in the frustum: a zoomed
// camera cuts through parts); one made for the iso view at 2:1 does not.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "explosion_util.h"
#include "scene_util.h"

using namespace dismantle;
using namespace dismantle::test;

namespace {

// The orbit camera's orientation (ui/render/camera.cpp, Y up) at this yaw and pitch, with the
// spread of a field of view tanY up and aspect times that across.
ExplosionView orbitView(double yaw, double pitch, double tanY, double aspect) {
  const Vec3 forward = -Vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
  const Vec3 right = forward.cross(Vec3::UnitY()).normalized();
  return {right, right.cross(forward).normalized(), tanY * aspect, tanY};
}

struct Preset {
  const char* name;
  double yaw, pitch;
};
constexpr double kPi = 3.14159265358979;
const Preset kPresets[] = {{"iso", 0.6, 0.45},   {"front", 0, 0},     {"back", kPi, 0},       {"left", -kPi / 2, 0},
                           {"right", kPi / 2, 0}, {"top", 0, 1.55},   {"bottom", 0, -1.55}};

// The partitions that no travel gets clear in this view: their last leg runs so nearly along the
// line of sight that the depth-grown margin outruns what it moves across the screen (a part that
// leaves towards the eye in a front view stays over its start whatever the layout does), and
// those nested in them.
std::vector<int> unclearable(const Planner& p, const PlanResult& r, const ExplosionView& v) {
  std::vector<int> out;
  for (const SequenceStep& s : r.sequence) {
    const std::vector<Vec3> path = s.action.path(p.info().delta);
    const Vec3 w = screenMotion(path.empty() ? Vec3::UnitZ() : path.back().normalized(), v);
    if (!(std::abs(w.x()) > 1.01 * v.spreadX * std::abs(w.z()) || std::abs(w.y()) > 1.01 * v.spreadY * std::abs(w.z())))
      out.push_back(s.partition);
  }
  // And what they carry: a partition nested in one of them is moved by it after it was placed.
  std::vector<int> carried;
  for (const SequenceStep& s : r.sequence)
    for (int x : out)
      if (s.partition != x && nestedIn(p, s.partition, x)) carried.push_back(s.partition);
  out.insert(out.end(), carried.begin(), carried.end());
  return out;
}

}  // namespace

TEST_CASE("explosion for a preset, a wide view or a zoomed camera: apart on screen when laid out for that view") {
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> unit(-1, 1), u01(0, 1);
  const double tanY = std::tan(35.0 * kPi / 360.0);  // the orbit camera's field of view
  const ExplosionView iso = orbitView(kPresets[0].yaw, kPresets[0].pitch, tanY, 2.0);  // the old default
  int layouts = 0, cameras = 0, zoomed = 0, pairs = 0, skipped = 0, overlapsIso = 0, overlapsBounded = 0,
      overlapsBoundedIso = 0;
  for (int it = 0; it < 210; ++it) {
    NestedProblem np(rng, 3);
    Planner& p = np.p;
    const PlanResult& r = p.plan();
    if (!r.solved || r.sequence.size() < 2) continue;
    ++layouts;
    const Preset& preset = kPresets[it % 7];
    const double aspect = 1 + 4 * u01(rng);  // 1:1 to 5:1
    const std::string presetName = preset.name;
    CAPTURE(presetName);
    CAPTURE(aspect);
    const ExplosionView view = orbitView(preset.yaw, preset.pitch, tanY, aspect);
    ExplosionParams params;
    params.view = view;
    params.screenTravel = 1e4;  // unbounded in effect: every pair that can be got apart is
    const ExplosionLayout lay = p.explosion(params);
    params.view = iso;
    const ExplosionLayout isoLay = p.explosion(params);
    // With the default bound on the extra travel, as the workbench lays them out.
    ExplosionParams bounded;
    bounded.view = view;
    const ExplosionLayout boundedLay = p.explosion(bounded);
    bounded.view = iso;
    const ExplosionLayout boundedIso = p.explosion(bounded);
    const std::vector<int> skip = unclearable(p, r, view);
    skipped += int(skip.size());
    const double L = np.s.as.diameter;
    for (const ExplosionLayout* l : {&lay, &isoLay, &boundedLay, &boundedIso}) {
      Aabb all;
      const std::vector<Vec3> corners = drawnCorners(p, *l, all);
      for (int c = 0; c < 4; ++c) {
        // Framed snugly, from further away, and zoomed in (a third to nine tenths of the framing
        // distance) with the axis panned off the middle.
        const double farther = c == 0 ? 1.0 : c == 1 ? 1.0 + 2.0 * u01(rng) : 0.3 + 0.6 * u01(rng);
        const Vec3 target = all.center() + (c < 2 ? 0.1 : 0.3) * L * Vec3(unit(rng), unit(rng), unit(rng));
        const Perspective cam = framing(corners, view, view.spreadX, view.spreadY, target, farther);
        int n = 0;
        const int overlaps = perspectiveOverlaps(p, r, *l, cam, n, skip);
        if (l == &lay) {
          ++cameras, zoomed += c >= 2, pairs += n;
          CHECK_MESSAGE(overlaps == 0, "it " << it << " camera " << c);
        }
        (l == &isoLay ? overlapsIso : l == &boundedLay ? overlapsBounded : overlapsBoundedIso) += overlaps * (l != &lay);
      }
    }
  }
  MESSAGE(layouts << " layouts, " << cameras << " cameras (" << zoomed << " zoomed in), " << pairs
                  << " pairs apart in each picture, " << skipped
                  << " partitions leaving along the line of sight left out; laid out for iso at 2:1: " << overlapsIso
                  << " overlaps with the same cameras; with the default travel bound " << overlapsBounded << " (for iso "
                  << overlapsBoundedIso << ")");
  CHECK(layouts > 100);
  CHECK(pairs > 1000);
  CHECK(overlapsIso > 0);  // the property is laying out for the view drawn
  CHECK(overlapsBounded < overlapsBoundedIso);
}
