#include "engine/io/inventor_writer.h"

#include <cstdio>
#include <string>
#include <vector>

namespace dismantle {
namespace {

// Coin's string reader unescapes \" only (a backslash elsewhere stays literal), so only quotes
// are escaped; a name ending in a backslash cannot be written faithfully and loses it.
std::string quoted(std::string s) {
  while (!s.empty() && s.back() == '\\') s.pop_back();
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q.push_back('\\');
    q.push_back(c);
  }
  return q + "\"";
}

}  // namespace

void writeInventor(std::ostream& out, const Assembly& as) {
  char buf[160];
  out << "#Inventor V2.1 ascii\n\n# dismantle export: " << as.parts.size() << " parts, " << as.groups.size()
      << " part groups, " << as.meshes.size() << " meshes\nSeparator {\n";
  std::vector<bool> written(as.meshes.size(), false);
  for (const Part& p : as.parts) {
    const PartGroup& g = as.groups[p.group];
    out << "  Separator {\n    Label { label " << quoted(p.name) << " }\n    MatrixTransform { matrix\n";
    // Inventor matrices act on row vectors: row r holds column r of R; the last row is t.
    for (int r = 0; r < 3; ++r) {
      std::snprintf(buf, sizeof buf, "      %.17g %.17g %.17g 0\n", g.R(0, r), g.R(1, r), g.R(2, r));
      out << buf;
    }
    std::snprintf(buf, sizeof buf, "      %.17g %.17g %.17g 1 }\n", p.offset.x(), p.offset.y(), p.offset.z());
    out << buf;
    if (written[g.mesh]) {
      out << "    USE _+" << g.mesh << "\n  }\n";
      continue;
    }
    written[g.mesh] = true;
    const Mesh& m = as.meshes[g.mesh];
    // "_+k": Coin's own spelling for shared unnamed nodes; readers take it as no name.
    out << "    DEF _+" << g.mesh << " Group {\n      Coordinate3 { point [\n";
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
      std::snprintf(buf, sizeof buf, "        %.9g %.9g %.9g%s\n", m.vertices[i].x(), m.vertices[i].y(), m.vertices[i].z(),
                    i + 1 < m.vertices.size() ? "," : "");
      out << buf;
    }
    out << "      ] }\n      IndexedFaceSet { coordIndex [\n";
    for (std::size_t i = 0; i < m.triangles.size(); ++i) {
      const Tri& t = m.triangles[i];
      out << "        " << t[0] << ", " << t[1] << ", " << t[2] << ", -1" << (i + 1 < m.triangles.size() ? ",\n" : "\n");
    }
    out << "      ] }\n    }\n  }\n";
  }
  out << "}\n";
}

}  // namespace dismantle
