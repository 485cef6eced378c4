#include "engine/io/obj_writer.h"

#include <cstdio>

namespace dismantle {

void writeObj(std::ostream& out, const Assembly& as, const std::vector<Mesh>& shapes) {
  out << "# dismantle export: " << as.parts.size() << " parts\n";
  std::size_t base = 1;
  char buf[128];
  for (const Part& p : as.parts) {
    const Mesh& m = shapes[p.group];
    out << "o " << p.name << "\n";
    for (const Vec3& v : m.vertices) {
      const Vec3 w = v + p.offset;
      // %.17g round-trips doubles exactly.
      std::snprintf(buf, sizeof buf, "v %.17g %.17g %.17g\n", w.x(), w.y(), w.z());
      out << buf;
    }
    for (const Tri& t : m.triangles) out << "f " << t[0] + base << ' ' << t[1] + base << ' ' << t[2] + base << "\n";
    base += m.vertices.size();
  }
}

void writeObj(std::ostream& out, const Assembly& as) {
  std::vector<Mesh> shapes;
  shapes.reserve(as.groups.size());
  for (const PartGroup& g : as.groups) shapes.push_back(g.shape);
  writeObj(out, as, shapes);
}

}  // namespace dismantle
