#pragma once
// CAD-like test parts (issue 18): what STEP/glTF/Inventor exports look like, not what our
// sample builders make — every B-rep face tessellated on its own (own vertex copies, its own
// resolution, so neighbouring faces meet at T-junctions and, on curved edges, with real cracks
// of the chord's sagitta), coordinates jittered as a float round trip would, thin curved shells
// that shrinking nearly collapses, open surfaces (cylinders without caps) and parts nested in
// one another.
#include <functional>
#include <random>

#include "engine/assembly/assembly.h"
#include "engine/geometry/mesh.h"

namespace dismantle::test {

// The unit parameter cube's six faces, face f an n[f] × n[f] grid with its own vertex copies,
// mapped through `map` (orientation-preserving, so outward faces stay outward), each copy then
// moved by up to `jitter`.
Mesh patchedSolid(const std::function<Vec3(const Vec3&)>& map, const int n[6], double jitter, std::mt19937_64& rng);

// A bent plate: radius R..R+t around the y axis, angle phi0..phi1 (radians, from +x towards +z),
// y in [0, w]; per-face resolutions n (0: along the angle and the radius of the two side walls).
Mesh curvedShell(double R, double t, double phi0, double phi1, double w, const int n[6], double jitter,
                 std::mt19937_64& rng);

// A cylinder's side only (no caps: an open surface), axis y, y in [y0, y1], normals outwards;
// inwards when `inward` (the bore of a surface model).
Mesh openCylinder(double r, double y0, double y1, int segments, bool inward = false);

// A closed cylinder (pin), axis y.
Mesh closedCylinder(double r, double y0, double y1, int segments);

// Random scenes of such parts, placed so they touch, nest or sit in each other's slots; part 0
// sometimes fixed. Kinds: 0 a curved shell clipped around a pin with a block in its hollow, 1
// cracked boxes stacked and nested in a channel, 2 a pin in an open bore and an open sleeve on a
// pin, 3 a mix of them, 4 a thin bent wing (knife edges, long thin triangles) held in a slot.
std::vector<RawPart> cadLikeScene(std::mt19937_64& rng, int kind);

}  // namespace dismantle::test
