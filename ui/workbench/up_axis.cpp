#include "ui/workbench/up_axis.h"

#include <nlohmann/json.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <fstream>

namespace dismantle::ui {
namespace {

// The leading comment lines of a text file (at most 4 KiB read): where OBJ exporters and
// converters name themselves.
std::string leadingComments(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::string header, line;
  while (header.size() < 4096 && std::getline(in, line)) {
    if (line.empty()) continue;
    if (line[0] != '#') break;
    header += line + "\n";
  }
  return header;
}

// A clear base along `candidate` rather than `current`: it covers at least `minFraction` of the
// footprint and at least three times what rests along `current`.
bool clearBase(const Assembly& as, int candidate, int current, double minFraction) {
  const double c = baseFraction(as, candidate);
  return c >= minFraction && c >= 3.0 * baseFraction(as, current);
}

}  // namespace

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

double baseFraction(const Assembly& as, int axis) {
  const Vec3 extent = as.bbox.hi - as.bbox.lo;
  const double footprint = extent[(axis + 1) % 3] * extent[(axis + 2) % 3];
  return footprint > 0 ? restingArea(as, axis) / footprint : 0.0;
}

bool objHeaderSaysYUp(const std::string& header) {
  std::string h = header;
  std::transform(h.begin(), h.end(), h.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  for (const char* hint : {".iv", ".wrl", "inventor", "vrml", "blender"})
    if (h.find(hint) != std::string::npos) return true;
  return false;
}

UpAxis upAxisFor(const Assembly& as) {
  constexpr int kY = 1, kZ = 2;
  if (as.format == "iv" || as.format == "wrl") return UpAxis::Y;
  if (as.format == "obj" && objHeaderSaysYUp(leadingComments(as.file))) return UpAxis::Y;
  if (as.format == "gltf" || as.format == "glb")  // the spec's +Y is a weak hint (see the header)
    return clearBase(as, kZ, kY, 0.2) ? UpAxis::Z : UpAxis::Y;
  return clearBase(as, kY, kZ, 0.5) ? UpAxis::Y : UpAxis::Z;
}

UpAxis upAxisOfView(const Assembly& assembly, const std::string& viewJson) {
  const nlohmann::json view = nlohmann::json::parse(viewJson, nullptr, false);
  UpAxis up = UpAxis::Auto;
  if (view.is_object() && view.contains("up") && view["up"].is_string()) parseUpAxis(view["up"].get<std::string>(), up);
  return up == UpAxis::Auto ? upAxisFor(assembly) : up;
}

}  // namespace dismantle::ui
