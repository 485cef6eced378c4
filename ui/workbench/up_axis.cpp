#include "ui/workbench/up_axis.h"

#include <Eigen/Geometry>
#include <algorithm>

namespace dismantle::ui {

double restingArea(const Assembly& as, int axis) {
  const double lo = as.bbox.lo[axis], band = 0.05 * (as.bbox.hi[axis] - lo);
  double area = 0;
  for (const Part& part : as.parts) {
    const Mesh& m = as.groups[std::size_t(part.group)].shape;
    if (m.vertices.empty() || as.partBox(part.index).lo[axis] - lo > band) continue;  // not at the bottom
    for (const Tri& t : m.triangles) {
      const Vec3 a = m.vertices[t[0]] + part.offset, b = m.vertices[t[1]] + part.offset,
                 c = m.vertices[t[2]] + part.offset;
      const double n = (b - a).cross(c - a)[axis];  // twice the projected area, signed
      if (n < 0 && std::max({a[axis], b[axis], c[axis]}) - lo <= band) area -= 0.5 * n;
    }
  }
  return area;
}

UpAxis upAxisFor(const Assembly& as) {
  if (as.format == "gltf" || as.format == "glb") return UpAxis::Y;  // by the glTF spec
  return restingArea(as, 2) > restingArea(as, 1) ? UpAxis::Z : UpAxis::Y;
}

}  // namespace dismantle::ui
