#pragma once
// Preprocessing parameters with the SPEC §3 defaults. All of them are recorded in the
// static-information file, so a result always says how it was made.
#include <string>
#include <vector>

#include "engine/geometry/types.h"

namespace dismantle {

struct PreprocessParams {
  double sigma = 0.02;        // shrink limit, fraction of the representative's bbox diagonal; 0 = off
  int lambda = 20;            // shrinking iterations
  // Cracks closed before shrinking (crack_repair.h): boundary vertices welded and T-junctions
  // split within this fraction of the representative's bbox diagonal; 0 = off.
  double crackTolerance = 1e-3;
  double fovDeg = 2.0;        // full angle α of the singular-sample frustum
  int res = 5;                // res×res samples per singular direction; odd, 1..7 (mask fits 64 bits)
  double contactD = -1.0;     // contact threshold D; < 0 means the default 0.001·L
  int stops = 255;            // n stops of a dual chain, Δ = L/n
  std::vector<std::string> fixed;       // part names
  std::vector<std::string> separators;  // part names (separators are fixed too)
  std::vector<Vec3> extraDirections;    // user-added directions (normalised on use)
  std::string backend = "auto";         // auto | cpu | cuda

  // Empty when valid, else a message naming the bad parameter.
  std::string validate() const;
};

}  // namespace dismantle
