#pragma once
// Random but consistent StaticInfo values (every field exercised, awkward doubles included) and
// a bit-exact comparison, for the store's round-trip tests.
#include <random>
#include <string>

#include "engine/preprocess/static_info.h"

namespace dismantle::testing {

StaticInfo randomStaticInfo(std::mt19937_64& rng, int maxParts = 20);

// Empty when a and b are identical, doubles compared by bit pattern; else the first difference.
std::string firstDifference(const StaticInfo& a, const StaticInfo& b);

}  // namespace dismantle::testing
