#include "engine/plan/workspace_params.h"

#include <nlohmann/json.hpp>

#include "engine/core/error.h"

namespace dismantle {

nlohmann::json paramsToJson(const PreprocessParams& p) {
  nlohmann::json dirs = nlohmann::json::array();
  for (const Vec3& d : p.extraDirections) dirs.push_back({d.x(), d.y(), d.z()});
  // τ: a number, or "off" (JSON has no infinity); absent or negative = the default.
  const nlohmann::json tolerance = p.toleranceOff() ? nlohmann::json("off") : nlohmann::json(p.tolerance);
  return {{"sigma", p.sigma},      {"tolerance", tolerance},      {"lambda", p.lambda}, {"crack_tolerance", p.crackTolerance},  {"fov_deg", p.fovDeg}, {"res", p.res},
          {"contact", p.contactD}, {"stops", p.stops},    {"fixed", p.fixed},    {"separators", p.separators},
          {"directions", dirs},    {"backend", p.backend}};
}

PreprocessParams paramsFromJson(const nlohmann::json& j) {
  if (!j.is_object()) throw Error("preprocess parameters must be an object");
  PreprocessParams p;
  try {
    p.sigma = j.value("sigma", p.sigma);
    p.lambda = j.value("lambda", p.lambda);
    if (j.contains("tolerance")) {
      const nlohmann::json& t = j.at("tolerance");
      if (t.is_string() && t.get<std::string>() == "off") p.tolerance = PreprocessParams::kToleranceOff;
      else if (t.is_number()) p.tolerance = t.get<double>();
      else throw Error("preprocess parameters: tolerance must be a number or \"off\"");
    }
    p.crackTolerance = j.value("crack_tolerance", p.crackTolerance);
    p.fovDeg = j.value("fov_deg", p.fovDeg);
    p.res = j.value("res", p.res);
    p.contactD = j.value("contact", p.contactD);  // < 0: the default 0.001·L
    p.stops = j.value("stops", p.stops);
    p.fixed = j.value("fixed", p.fixed);
    p.separators = j.value("separators", p.separators);
    p.backend = j.value("backend", p.backend);
    if (j.contains("directions"))
      for (const nlohmann::json& d : j.at("directions")) {
        if (!d.is_array() || d.size() != 3) throw Error("a direction must have 3 numbers");
        p.extraDirections.emplace_back(d[0].get<double>(), d[1].get<double>(), d[2].get<double>());
      }
  } catch (const nlohmann::json::exception& e) {
    throw Error(std::string("preprocess parameters: ") + e.what());
  }
  if (const std::string problem = p.validate(); !problem.empty()) throw Error("preprocess parameters: " + problem);
  return p;
}

}  // namespace dismantle
