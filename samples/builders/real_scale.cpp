#include "samples/builders/real_scale.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace dismantle::samples {

std::vector<std::string> realScaleSources(const std::string& dataDir) {
  return {dataDir + "/gltf_2CylinderEngine/2CylinderEngine.gltf",
          dataDir + "/obj_asap_beam_assembly/derived/beam_assembly_from_viz_data.glb",
          dataDir + "/step_as1-oc-214/derived/as1-oc-214.glb"};
}

std::vector<RawPart> realScaleParts(const std::vector<Assembly>& sources, int copies) {
  std::vector<RawPart> out;
  if (sources.empty() || copies <= 0) return out;
  // Rows of `perRow` copies along x, rows along y, layers of perRow² along z: each copy starts
  // where the box of the one before it ends (x), rows and layers where the tallest before ends.
  const int perRow = std::max(1, static_cast<int>(std::ceil(std::cbrt(static_cast<double>(copies)))));
  double x = 0, y = 0, z = 0, rowHeight = 0, layerDepth = 0;
  for (int c = 0; c < copies; ++c) {
    const Assembly& src = sources[static_cast<std::size_t>(c) % sources.size()];
    // A rotation of its own per copy (about a skew axis, by an angle no two copies share mod 2π).
    const Mat3 R = Eigen::AngleAxisd(0.7 + 1.3 * c, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    std::vector<Mesh> meshes;
    Aabb box;
    for (int p = 0; p < static_cast<int>(src.parts.size()); ++p) {
      meshes.push_back(src.worldMesh(p).transformed(R, Vec3::Zero()));
      const Aabb b = meshes.back().bbox();
      box.extend(b.lo);
      box.extend(b.hi);
    }
    if (c % perRow == 0 && c > 0) {
      x = 0;
      y += rowHeight;
      rowHeight = 0;
    }
    if (c % (perRow * perRow) == 0 && c > 0) {
      y = 0;
      z += layerDepth;
      layerDepth = 0;
    }
    const Vec3 size = box.hi - box.lo;
    const Vec3 t = Vec3(x, y, z) - box.lo;
    x += size.x();
    rowHeight = std::max(rowHeight, size.y());
    layerDepth = std::max(layerDepth, size.z());
    for (std::size_t p = 0; p < meshes.size(); ++p) {
      RawPart part;
      part.name = "copy" + std::to_string(c) + "/" + src.parts[p].name;
      part.mesh = meshes[p].translated(t);
      out.push_back(std::move(part));
    }
  }
  return out;
}

}  // namespace dismantle::samples
