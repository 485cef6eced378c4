#include "engine/preprocess/params.h"

#include <cmath>

namespace dismantle {

std::string PreprocessParams::validate() const {
  if (!std::isfinite(sigma) || sigma < 0 || sigma >= 0.5) return "--sigma must be in [0, 0.5), got " + std::to_string(sigma);
  if (std::isnan(tolerance)) return "--tolerance must be a distance in model units or 'off', got nan";
  if (!std::isfinite(crackTolerance) || crackTolerance < 0 || crackTolerance > 0.01)
    return "--crack-tolerance must be in [0, 0.01], got " + std::to_string(crackTolerance);
  if (lambda < 0 || lambda > 1000) return "--lambda must be in [0, 1000], got " + std::to_string(lambda);
  if (!std::isfinite(fovDeg) || fovDeg < 0 || fovDeg >= 90) return "--fov must be in [0, 90) degrees, got " + std::to_string(fovDeg);
  if (res < 1 || res > 7 || res % 2 == 0) return "--res must be odd and in 1..7, got " + std::to_string(res);
  if (!std::isfinite(contactD)) return "--contact must be finite";
  if (stops < 1 || stops > 65535) return "--stops must be in 1..65535, got " + std::to_string(stops);
  if (backend != "auto" && backend != "cpu" && backend != "cuda") return "--backend must be auto, cpu or cuda, got '" + backend + "'";
  for (const Vec3& d : extraDirections)
    if (!d.allFinite() || d.norm() < 1e-9) return "--direction must be a finite non-zero vector";
  return {};
}

}  // namespace dismantle
