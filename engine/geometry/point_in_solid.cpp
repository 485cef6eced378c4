#include "engine/geometry/point_in_solid.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace dismantle {

double windingNumber(const Mesh& mesh, const Vec3& p) {
  // Solid angle of each triangle seen from p (Van Oosterom & Strackee), summed / 4π.
  double sum = 0;
  for (const Tri& t : mesh.triangles) {
    const Vec3 a = mesh.vertices[t[0]] - p, b = mesh.vertices[t[1]] - p, c = mesh.vertices[t[2]] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    sum += 2.0 * std::atan2(num, den);
  }
  return sum / (4.0 * std::numbers::pi);
}

SolidInsideTest::SolidInsideTest(const Mesh& mesh) : mesh_(mesh), bvh_(Bvh::ofTriangles(mesh)) {}

bool SolidInsideTest::castRay(const Vec3& p, const Vec3& dir, int* w) const {
  const Vec3 inv(1.0 / dir.x(), 1.0 / dir.y(), 1.0 / dir.z());
  const double scale = bvh_.bounds().diagonal() + (p - bvh_.bounds().center()).norm();
  bool ambiguous = false;
  int sum = 0;
  bvh_.traverse(
      [&](const Aabb& box) {
        // Slab test, slightly inflated so rounding never skips a box the ray grazes.
        double t0 = 0, t1 = std::numeric_limits<double>::infinity();
        const double pad = 1e-9 * scale;
        for (int k = 0; k < 3; ++k) {
          double a = (box.lo[k] - pad - p[k]) * inv[k], b = (box.hi[k] + pad - p[k]) * inv[k];
          if (a > b) std::swap(a, b);
          t0 = std::max(t0, a);
          t1 = std::min(t1, b);
        }
        return t0 <= t1;
      },
      [&](std::uint32_t tri) {
        const Tri& t = mesh_.triangles[tri];
        const Vec3& a = mesh_.vertices[t[0]];
        const Vec3 e1 = mesh_.vertices[t[1]] - a, e2 = mesh_.vertices[t[2]] - a;
        const Vec3 pv = dir.cross(e2);
        const double det = e1.dot(pv);
        const double eps = 1e-10;
        const double lenScale = e1.norm() * e2.norm();
        const Vec3 tv = p - a;
        if (std::abs(det) <= eps * lenScale) {
          // Ray parallel to the triangle: only ambiguous when it lies in its plane.
          const Vec3 n = e1.cross(e2);
          if (std::abs(n.dot(tv)) <= eps * lenScale * scale) ambiguous = true;
          return !ambiguous;
        }
        const double u = tv.dot(pv) / det;
        const Vec3 qv = tv.cross(e1);
        const double v = dir.dot(qv) / det;
        const double s = e2.dot(qv) / det;
        const double margin = 1e-9;
        if (u < -margin || v < -margin || u + v > 1 + margin) return true;  // clear miss
        if (s < -margin * scale) return true;                                // behind the point
        if (u <= margin || v <= margin || u + v >= 1 - margin || s <= margin * scale) {
          ambiguous = true;  // near an edge, a vertex, or p on the surface
          return false;
        }
        sum += det < 0 ? 1 : -1;  // det < 0: leaving through an outward face
        return true;
      });
  if (ambiguous) return true;
  *w = sum;
  return false;
}

int SolidInsideTest::winding(const Vec3& p) const {
  if (bvh_.empty()) return 0;
  static const Vec3 dirs[] = {
      Vec3(0.5773502691896258, 0.5773502691896258, 0.5773502691896258),
      Vec3(0.2672612419124244, -0.5345224838248488, 0.8017837257372732),
      Vec3(-0.7071067811865475, 0.1414213562373095, 0.6928203230275509),
      Vec3(0.3333333333333333, 0.6666666666666666, -0.6666666666666666),
      Vec3(-0.4850712500726659, -0.7276068751089989, -0.4850712500726659),
      Vec3(0.8451542547285166, -0.1690308509457033, -0.5070925528371099),
  };
  for (const Vec3& d : dirs) {
    int w = 0;
    if (!castRay(p, d.normalized(), &w)) return w;
  }
  return static_cast<int>(std::lround(windingNumber(mesh_, p)));
}

}  // namespace dismantle
