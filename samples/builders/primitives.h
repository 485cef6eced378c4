#pragma once
// A small mesh toolkit for the sample assemblies: closed, consistently outward-oriented triangle
// meshes of the shapes mechanical CAD exports are made of (boxes, cylinders, tubes, hex nuts,
// bolts, threads). Plates with holes and other blocky parts live in cell_solid.h.
//
// Coordinates are snapped to a grid of 1/1024 (kGrid) around dyadic centres. Such numbers are
// exact in float as well as double for |x| < 16384, so a part written to OBJ and read back
// through a float reader keeps identical copies identical (part grouping, §3.3.3), and two parts
// built to touch along a surface share exactly the same vertices.
#include <cmath>
#include <vector>

#include "engine/geometry/mesh.h"

namespace dismantle::samples {

constexpr double kGrid = 1.0 / 1024.0;
double snap(double x);
Vec3 snap(const Vec3& v);

// A ring: points around the local z axis, one per angle index, counter-clockwise seen from +z.
// Rings of one solid all have the same number of points; point i of consecutive rings is joined.
using Ring = std::vector<Vec3>;

// n points of a circle of radius r at height z, angles 2*pi*i/n + phase (i = 0..n-1).
Ring circleRing(double r, double z, int n, double phase = 0.0);
// n points on a regular polygon (sides sides, apothem a) hit by the rays of circleRing's angles.
// firstCorner is the angle of one corner; n must be a multiple of sides and firstCorner a
// multiple of 2*pi/n (minus phase) so every corner is a sample and the polygon is exact.
Ring polygonRing(int sides, double apothem, double firstCorner, double z, int n, double phase = 0.0);
// Ring with radius radiusAt(i) for angle index i.
template <class F>
Ring radialRing(F radiusAt, double z, int n, double phase = 0.0);

// The solid swept through a sequence of rings. Consecutive rings are joined by quad strips.
// cyclic: the last ring joins the first (a solid with a through hole: tube, nut, washer);
// otherwise the first and last ring are closed by fans to their centres (rod, bolt, piston).
// The result is oriented outward (flipped if its signed volume came out negative).
Mesh sweepRings(const std::vector<Ring>& rings, bool cyclic);

// Shapes along the z axis, centred on it.
Mesh cylinder(double r, double z0, double z1, int n);
Mesh tube(double rIn, double rOut, double z0, double z1, int n);
// Hexagonal prism/nut: across flats af; flats face +-x when flatsFacingX, else corners do.
Mesh hexPrism(double af, double z0, double z1, int n, bool flatsFacingX = false);
Mesh hexNut(double af, double holeR, double z0, double z1, int n, bool flatsFacingX = false);
// Hex-head bolt: head [z0, z0 + headH] of across flats af, shank radius r up to z1.
Mesh hexBolt(double af, double headH, double r, double z0, double z1, int n);
// Round-head (socket) screw: head radius rh on top [z1 - headH, z1], shank radius r from z0.
Mesh capScrew(double rh, double headH, double r, double z0, double z1, int n);

// Signed volume (positive for an outward-oriented closed mesh).
double signedVolume(const Mesh& m);
// Flips every triangle when the signed volume is negative.
void orientOutward(Mesh& m);
// Rotation taking +z to the unit vector axis (shortest arc; a fixed choice for axis = -z).
Mat3 rotationZTo(const Vec3& axis);
Mat3 rotationAbout(const Vec3& axis, double angle);
// Rotated about the origin, then snapped to the grid.
Mesh rotatedSnapped(const Mesh& m, const Mat3& R);

template <class F>
Ring radialRing(F radiusAt, double z, int n, double phase) {
  Ring ring;
  ring.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double a = phase + 2.0 * 3.14159265358979323846 * i / n;
    const double r = radiusAt(i);
    ring.push_back(snap(Vec3(r * std::cos(a), r * std::sin(a), z)));
  }
  return ring;
}

}  // namespace dismantle::samples
