// The default sample: a small screw press in the spirit of the thesis's Press (§5.2.1,
// Fig. 3.18/3.19, Table 5.1: 23 parts, only the base plate stays). Units are millimetres.
//
//   base (fixed) ─ two columns bolted from below ─ platen sliding on the columns ─ crosshead on
//   the column studs, held by washers and nuts ─ spindle through the crosshead and its nut,
//   pushing the platen ─ hub on the spindle's top with two handle arms and knobs ─ an anvil on
//   the base held by four cap screws that only come out with a dual motion (up, then sideways).
//
// Sliding and threaded fits are modelled as exactly coincident surfaces (same 24-gon), as CAD
// exports of nominal geometry have them; nothing overlaps in volume.
#include "samples/builders/cell_solid.h"
#include "samples/builders/primitives.h"
#include "samples/builders/samples.h"

namespace dismantle::samples {
namespace {

constexpr int kSeg = 24;  // round features: a multiple of 24 gives exact hexagons and hole cells

RawPart placed(const std::string& name, const Mesh& mesh, const Vec3& t) { return RawPart{name, mesh, Mat3::Identity(), t}; }

}  // namespace

std::vector<RawPart> pressParts() {
  std::vector<RawPart> parts;
  parts.push_back(placed("base",
                         plateWithHoles(Vec3(-120, -60, 0), Vec3(120, 60, 20),
                                        {{-90, 0, 6}, {90, 0, 6}, {-30, -20, 4}, {30, -20, 4}, {-30, 20, 4}, {30, 20, 4}}, 8, kSeg),
                         Vec3::Zero()));
  parts.push_back(placed("anvil",
                         plateWithHoles(Vec3(-45, -35, 20), Vec3(45, 35, 40), {{-30, -20, 4}, {30, -20, 4}, {-30, 20, 4}, {30, 20, 4}}, 8, kSeg),
                         Vec3::Zero()));
  // Cap screws: shank r4 from z10 (inside the base) up through the anvil, head r7 on the anvil.
  const Mesh screw = capScrew(7, 6, 4, 10, 46, kSeg);
  for (double y : {-20.0, 20.0})
    for (double x : {-30.0, 30.0}) parts.push_back(placed("anvil_screw", screw, Vec3(x, y, 0)));

  // Column: body r15 on the base, stud r10 through the crosshead, blind hole r6 from below.
  const Mesh column = sweepRings({circleRing(6, 35, kSeg), circleRing(6, 20, kSeg), circleRing(15, 20, kSeg),
                                  circleRing(15, 220, kSeg), circleRing(10, 220, kSeg), circleRing(10, 264, kSeg)},
                                 false);
  const Mesh columnBolt = hexBolt(18, 8, 6, -8, 33, kSeg);
  for (double x : {-90.0, 90.0}) parts.push_back(placed("column", column, Vec3(x, 0, 0)));
  for (double x : {-90.0, 90.0}) parts.push_back(placed("column_bolt", columnBolt, Vec3(x, 0, 0)));

  parts.push_back(placed("platen", plateWithHoles(Vec3(-110, -30, 120), Vec3(110, 30, 140), {{-90, 0, 15}, {90, 0, 15}}, 17, kSeg),
                         Vec3::Zero()));
  parts.push_back(placed("crosshead",
                         plateWithHoles(Vec3(-120, -30, 220), Vec3(120, 30, 250), {{-90, 0, 10}, {0, 0, 12}, {90, 0, 10}}, 15, kSeg),
                         Vec3::Zero()));
  const Mesh washer = tube(10, 17, 250, 253, kSeg);
  const Mesh columnNut = hexNut(30, 10, 253, 264, kSeg);
  for (double x : {-90.0, 90.0}) parts.push_back(placed("washer", washer, Vec3(x, 0, 0)));
  for (double x : {-90.0, 90.0}) parts.push_back(placed("column_nut", columnNut, Vec3(x, 0, 0)));

  // Spindle: r12 from the platen's top through crosshead and nut, r8 journal in the hub.
  parts.push_back(placed("spindle",
                         sweepRings({circleRing(12, 140, kSeg), circleRing(12, 300, kSeg), circleRing(8, 300, kSeg),
                                     circleRing(8, 320, kSeg)},
                                    false),
                         Vec3::Zero()));
  parts.push_back(placed("spindle_nut", hexNut(36, 12, 250, 266, kSeg), Vec3::Zero()));
  parts.push_back(placed("handle_hub", hexNut(40, 8, 300, 320, kSeg, /*flatsFacingX=*/true), Vec3::Zero()));
  // Arms along x against the hub's flats (x = +-20), knobs at their ends beyond the crosshead.
  const Mat3 zToX = rotationZTo(Vec3(1, 0, 0));
  const Mesh arm = rotatedSnapped(cylinder(5, 0, 105, kSeg), zToX);
  const Mesh knob = rotatedSnapped(cylinder(9, 0, 16, kSeg), zToX);
  parts.push_back(placed("handle_arm", arm, Vec3(20, 0, 310)));
  parts.push_back(placed("handle_arm", arm, Vec3(-125, 0, 310)));
  parts.push_back(placed("handle_knob", knob, Vec3(125, 0, 310)));
  parts.push_back(placed("handle_knob", knob, Vec3(-141, 0, 310)));
  return parts;
}

}  // namespace dismantle::samples
