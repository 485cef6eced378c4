// A threaded bolt and nut that only separate after shrinking (§3.3.4: "bolts may be reduced such
// that the threading is no longer considered an obstacle when testing translating motions").
//
// The thread is a helical ripple of the radius, r(theta, z) = r0 + c + h * (1 + cos(2*pi*u/p)) / 2
// with u = z - p * theta / (2*pi): pitch p = 2, depth h = 0.2. The nut's bore is the very same
// surface (same rings, same vertices), so the two touch everywhere along the nut and share no
// volume. Moving the nut by any t along the axis that is not a multiple of p puts some ridge of
// one into a ridge of the other (r(u - t) > r(u) somewhere): translation along +-z is blocked,
// and every other direction is blocked by the shank or the head. Shrinking moves each surface
// inward along its normal (here nearly radial: the flank slope is at most pi*h/p ≈ 0.31); once
// the bolt's surface has moved in by s_b and the nut's by s_n with (s_b + s_n) * 0.95 > h the
// ridges no longer meet and the nut runs off along +z. The σ = 0.02 caps are 0.02 x bounding-box
// diagonal: ≈ 0.77 (bolt) and ≈ 0.51 (nut), far above h = 0.2; the safety radius is not the
// limit either (rings 0.25 apart give ≈ 0.12 per iteration over λ = 20 iterations).
// clearance c > 0 (tests only) builds the pair as if shrunk radially by c/2 each.
#include <cmath>

#include "samples/builders/primitives.h"
#include "samples/builders/samples.h"

namespace dismantle::samples {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kSeg = 24;
constexpr double kPitch = 2.0, kDepth = 0.2, kR0 = 5.0, kStep = 0.25;

Ring threadRing(double z, double radialShift) {
  return radialRing(
      [&](int i) {
        const double theta = 2 * kPi * i / kSeg;
        const double u = z - kPitch * theta / (2 * kPi);
        return kR0 + radialShift + kDepth * 0.5 * (1 + std::cos(2 * kPi * u / kPitch));
      },
      z, kSeg);
}

}  // namespace

std::vector<RawPart> threadedBoltParts(double clearance) {
  // Bolt: hex head z 0..6 (across flats 16), threaded shank z 6..30.
  std::vector<Ring> bolt = {polygonRing(6, 8, 0, 0, kSeg), polygonRing(6, 8, 0, 6, kSeg)};
  for (double z = 6; z <= 30 + 1e-9; z += kStep) bolt.push_back(threadRing(z, -clearance / 2));
  // Nut: z 14..22, hex outside, the bolt's thread surface inside.
  std::vector<Ring> nut = {polygonRing(6, 8, 0, 14, kSeg), polygonRing(6, 8, 0, 22, kSeg)};
  for (double z = 22; z >= 14 - 1e-9; z -= kStep) nut.push_back(threadRing(z, clearance / 2));
  return {
      {"bolt", sweepRings(bolt, false), Mat3::Identity(), Vec3::Zero()},
      {"nut", sweepRings(nut, true), Mat3::Identity(), Vec3::Zero()},
  };
}

std::vector<RawPart> threadedBoltParts() { return threadedBoltParts(0.0); }

}  // namespace dismantle::samples
