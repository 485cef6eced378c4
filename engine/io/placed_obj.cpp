#include "engine/io/placed_obj.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/core/error.h"
#include "engine/io/file_bytes.h"
#include "engine/io/obj_reader.h"

namespace dismantle {

Mat3 eulerXyzExtrinsic(double rx, double ry, double rz) {
  using Eigen::AngleAxisd;
  return (AngleAxisd(rz, Vec3::UnitZ()) * AngleAxisd(ry, Vec3::UnitY()) * AngleAxisd(rx, Vec3::UnitX())).toRotationMatrix();
}

std::vector<RawPart> readPlacedObjParts(const std::string& jsonPath, const LoadOptions& options,
                                        std::vector<std::string>* warnings) {
  const std::string text = readFileBytes(jsonPath, options);
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) throw InputError(jsonPath, "not valid JSON");
  if (!j.is_object() || j.empty())
    throw InputError(jsonPath, "expected an object of parts {\"NAME\": {\"final_state\": [x,y,z,rx,ry,rz]}, ...}");
  if (j.size() > options.maxParts)
    throw InputError(jsonPath, std::to_string(j.size()) + " parts exceed the limit of " + std::to_string(options.maxParts));
  const std::filesystem::path dir = std::filesystem::path(jsonPath).parent_path();
  std::vector<RawPart> parts;
  std::size_t triangles = 0;
  for (const auto& [name, entry] : j.items()) {
    const nlohmann::ordered_json* pose = nullptr;
    if (entry.is_object() && entry.contains("final_state")) pose = &entry["final_state"];
    else if (entry.is_object() && entry.contains("pose")) pose = &entry["pose"];
    if (!pose || !pose->is_array() || pose->size() != 6)
      throw InputError(jsonPath, "part '" + name + "': needs \"final_state\": [x, y, z, rx, ry, rz]");
    double s[6];
    for (int k = 0; k < 6; ++k) {
      if (!(*pose)[k].is_number()) throw InputError(jsonPath, "part '" + name + "': pose entry " + std::to_string(k) + " is not a number");
      s[k] = (*pose)[k].get<double>();
      if (!std::isfinite(s[k])) throw InputError(jsonPath, "part '" + name + "': pose entry " + std::to_string(k) + " is not finite");
    }
    if (name.find('/') != std::string::npos || name.find("..") != std::string::npos)
      throw InputError(jsonPath, "part '" + name + "': the name must be a plain file name");
    const std::string objPath = (dir / (name + ".obj")).string();
    LoadOptions partOptions = options;
    partOptions.maxTriangles = options.maxTriangles - triangles;
    std::vector<RawPart> pieces = readObjParts(objPath, partOptions, warnings);
    RawPart p;
    p.name = name;
    for (const RawPart& piece : pieces) {  // one file = one part
      p.mesh.append(piece.mesh);
      p.precision = std::max(p.precision, piece.precision);
    }
    p.R = eulerXyzExtrinsic(s[3], s[4], s[5]);
    p.t = Vec3(s[0], s[1], s[2]);
    triangles += p.mesh.triangleCount();
    parts.push_back(std::move(p));
  }
  return parts;
}

}  // namespace dismantle
