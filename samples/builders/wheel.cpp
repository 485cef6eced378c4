// A wheel of rotated repeated parts, like the mecanum wheel of §5.2.5: an octagonal hub (fixed)
// carries `rollers` roller units around its rim; unit k is unit 0 rotated by k * 360°/rollers
// about the wheel axis z. A unit is a barrel roller on an axle whose ends sit in two brackets
// standing on the hub's flat; the brackets end low enough (radius 78) that an axle sliding out
// along its axis passes over the neighbouring unit's bracket. All units share four meshes (hub, bracket, axle, roller) placed
// with rotations, so in memory the rotated copies share a mesh but not a group (a group needs
// equal R, §3.3.3: the thesis's 254 parts gave 246 groups for the same reason). Within a unit the
// two brackets are translated copies and form one group. OBJ stores world coordinates, so
// after a round trip every rotated copy has its own mesh.
#include <cmath>
#include <string>

#include "samples/builders/cell_solid.h"
#include "samples/builders/primitives.h"
#include "samples/builders/samples.h"

namespace dismantle::samples {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kSeg = 24;
constexpr double kApothem = 60;   // hub flats
constexpr double kRadial = 72;    // roller axis distance from the wheel axis

// Octagon hub, flats facing the roller units. Not snapped: the flats must lie exactly where the
// rotated brackets stand.
Mesh hub(int rollers) {
  std::vector<Ring> rings;
  const double corner = kApothem / std::cos(kPi / rollers);
  for (double z : {-15.0, 15.0}) {
    Ring r;
    for (int i = 0; i < rollers; ++i) {
      const double a = kPi / rollers + 2 * kPi * i / rollers;
      r.emplace_back(corner * std::cos(a), corner * std::sin(a), z);
    }
    rings.push_back(r);
  }
  return sweepRings(rings, false);
}

// Unit frame: local x radial, local z along the roller axis (tangential), local y = -wheel z.
Mesh roller() {
  std::vector<Ring> rings;
  for (int k = 0; k <= 6; ++k) {  // barrel: radius 10 in the middle, 7 at the ends
    const double z = -15 + 5 * k, r = 7 + 3 * (1 - (z / 15) * (z / 15));
    rings.push_back(circleRing(r, z, kSeg));
  }
  rings.push_back(circleRing(2, 15, kSeg));  // bore for the axle
  rings.push_back(circleRing(2, -15, kSeg));
  for (Ring& r : rings)
    for (Vec3& p : r) p.x() += kRadial;
  return sweepRings(rings, true);
}

}  // namespace

std::vector<RawPart> wheelParts(int rollers) {
  std::vector<RawPart> parts = {{"hub", hub(rollers), Mat3::Identity(), Vec3::Zero()}};
  Mat3 unitFrame;  // columns: images of local x, y, z
  unitFrame.col(0) = Vec3(1, 0, 0), unitFrame.col(1) = Vec3(0, 0, -1), unitFrame.col(2) = Vec3(0, 1, 0);
  const Mesh bracket = plateWithHoles(Vec3(60, -10, 15), Vec3(78, 10, 19), {{kRadial, 0, 2}}, 6, kSeg);
  Mesh axle = cylinder(2, -19, 19, kSeg);
  for (Vec3& v : axle.vertices) v.x() += kRadial;
  const Mesh barrel = roller();
  for (int k = 0; k < rollers; ++k) {
    const Mat3 R = rotationAbout(Vec3(0, 0, 1), 2 * kPi * k / rollers) * unitFrame;
    const std::string id = std::to_string(k + 1);
    parts.push_back({"bracket_" + id, bracket, R, Vec3::Zero()});
    parts.push_back({"bracket_" + id, bracket, R, R * Vec3(0, 0, -34)});
    parts.push_back({"axle_" + id, axle, R, Vec3::Zero()});
    parts.push_back({"roller_" + id, barrel, R, Vec3::Zero()});
  }
  return parts;
}

}  // namespace dismantle::samples
