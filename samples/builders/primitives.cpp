#include "samples/builders/primitives.h"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

namespace dismantle::samples {
namespace {

constexpr double kPi = 3.14159265358979323846;

void addTri(Mesh& m, std::size_t a, std::size_t b, std::size_t c) {
  m.triangles.push_back({static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(c)});
}

}  // namespace

double snap(double x) { return std::round(x / kGrid) * kGrid; }
Vec3 snap(const Vec3& v) { return Vec3(snap(v.x()), snap(v.y()), snap(v.z())); }

Ring circleRing(double r, double z, int n, double phase) {
  return radialRing([r](int) { return r; }, z, n, phase);
}

Ring polygonRing(int sides, double apothem, double firstCorner, double z, int n, double phase) {
  if (n % sides != 0) throw std::logic_error("polygonRing: sample count must be a multiple of the side count");
  const double sector = 2.0 * kPi / sides;
  return radialRing(
      [&](int i) {
        const double a = phase + 2.0 * kPi * i / n;
        // Angle of this ray relative to the normal of the flat it hits.
        double rel = std::fmod(a - firstCorner, sector);
        if (rel < 0) rel += sector;
        return apothem / std::cos(rel - 0.5 * sector);
      },
      z, n, phase);
}

Mesh sweepRings(const std::vector<Ring>& rings, bool cyclic) {
  if (rings.size() < 2) throw std::logic_error("sweepRings needs at least two rings");
  const std::size_t n = rings.front().size();
  Mesh m;
  for (const Ring& r : rings) {
    if (r.size() != n) throw std::logic_error("sweepRings: rings differ in size");
    m.vertices.insert(m.vertices.end(), r.begin(), r.end());
  }
  const std::size_t count = rings.size();
  const std::size_t strips = cyclic ? count : count - 1;
  for (std::size_t j = 0; j < strips; ++j) {
    const std::size_t a = j * n, b = ((j + 1) % count) * n;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t i1 = (i + 1) % n;
      addTri(m, a + i, a + i1, b + i1);
      addTri(m, a + i, b + i1, b + i);
    }
  }
  if (!cyclic) {
    for (int end = 0; end < 2; ++end) {
      const Ring& r = end == 0 ? rings.front() : rings.back();
      Vec3 c = Vec3::Zero();
      for (const Vec3& p : r) c += p;
      const std::size_t ci = m.vertices.size();
      m.vertices.push_back(snap(c / static_cast<double>(n)));
      const std::size_t base = end == 0 ? 0 : (count - 1) * n;
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t i1 = (i + 1) % n;
        if (end == 0)
          addTri(m, ci, base + i1, base + i);
        else
          addTri(m, ci, base + i, base + i1);
      }
    }
  }
  orientOutward(m);
  return m;
}

Mesh cylinder(double r, double z0, double z1, int n) {
  return sweepRings({circleRing(r, z0, n), circleRing(r, z1, n)}, false);
}

Mesh tube(double rIn, double rOut, double z0, double z1, int n) {
  return sweepRings({circleRing(rOut, z0, n), circleRing(rOut, z1, n), circleRing(rIn, z1, n), circleRing(rIn, z0, n)},
                    true);
}

namespace {
double hexFirstCorner(bool flatsFacingX) { return flatsFacingX ? kPi / 6.0 : 0.0; }
}  // namespace

Mesh hexPrism(double af, double z0, double z1, int n, bool flatsFacingX) {
  const double c = hexFirstCorner(flatsFacingX);
  return sweepRings({polygonRing(6, af / 2, c, z0, n), polygonRing(6, af / 2, c, z1, n)}, false);
}

Mesh hexNut(double af, double holeR, double z0, double z1, int n, bool flatsFacingX) {
  const double c = hexFirstCorner(flatsFacingX);
  return sweepRings({polygonRing(6, af / 2, c, z0, n), polygonRing(6, af / 2, c, z1, n), circleRing(holeR, z1, n),
                     circleRing(holeR, z0, n)},
                    true);
}

Mesh hexBolt(double af, double headH, double r, double z0, double z1, int n) {
  const double zh = z0 + headH;
  return sweepRings({polygonRing(6, af / 2, 0.0, z0, n), polygonRing(6, af / 2, 0.0, zh, n), circleRing(r, zh, n),
                     circleRing(r, z1, n)},
                    false);
}

Mesh capScrew(double rh, double headH, double r, double z0, double z1, int n) {
  const double zh = z1 - headH;
  return sweepRings({circleRing(r, z0, n), circleRing(r, zh, n), circleRing(rh, zh, n), circleRing(rh, z1, n)}, false);
}

double signedVolume(const Mesh& m) {
  double v = 0;
  for (const Tri& t : m.triangles)
    v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]]));
  return v / 6.0;
}

void orientOutward(Mesh& m) {
  if (signedVolume(m) >= 0) return;
  for (Tri& t : m.triangles) std::swap(t[1], t[2]);
}

Mat3 rotationAbout(const Vec3& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

Mat3 rotationZTo(const Vec3& axis) {
  const Vec3 a = axis.normalized();
  const Vec3 z(0, 0, 1);
  if ((a - z).norm() < 1e-12) return Mat3::Identity();
  if ((a + z).norm() < 1e-12) return rotationAbout(Vec3(1, 0, 0), kPi);
  return Eigen::Quaterniond::FromTwoVectors(z, a).toRotationMatrix();
}

Mesh rotatedSnapped(const Mesh& m, const Mat3& R) {
  Mesh out = m.transformed(R, Vec3::Zero());
  for (Vec3& v : out.vertices) v = snap(v);
  return out;
}

}  // namespace dismantle::samples
