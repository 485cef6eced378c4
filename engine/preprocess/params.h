#pragma once
// Preprocessing parameters with the SPEC §3 defaults. All of them are recorded in the
// static-information file, so a result always says how it was made.
#include <limits>
#include <string>
#include <vector>

#include "engine/geometry/types.h"

namespace dismantle {

// Default τ as a fraction of the assembly diagonal L: model units are arbitrary, so the only scale a
// default can take is the model's. 0.0075·L keeps the threaded bolt's 0.2 thread depth (L = 38.7,
// τ = 0.29) and refuses the press's 5 mm column shoulder through the crosshead (L = 449, τ = 3.4).
inline constexpr double kDefaultToleranceOfL = 0.0075;

struct PreprocessParams {
  double sigma = 0.02;        // shrink limit, fraction of the representative's bbox diagonal; 0 = off
  // Tolerance τ in model units (SPEC §3.2): no vertex moves further than τ/2, so a pair that is
  // free shrunk interferes by at most about τ on the originals, and plan steps whose interference
  // with the original meshes exceeds τ are infeasible. < 0: the default kDefaultToleranceOfL·L;
  // +inf ("off"): the thesis's σ cap alone, interference reported but not enforced.
  double tolerance = -1.0;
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

  // τ as used for an assembly of diameter L (the default resolved; +inf when off).
  double toleranceFor(double L) const { return tolerance < 0 ? kDefaultToleranceOfL * L : tolerance; }
  bool toleranceOff() const { return tolerance == kToleranceOff; }
  static constexpr double kToleranceOff = std::numeric_limits<double>::infinity();

  // Empty when valid, else a message naming the bad parameter.
  std::string validate() const;
};

}  // namespace dismantle
