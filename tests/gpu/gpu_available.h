#pragma once
// Whether this machine can run the CUDA tests. Tests that need a device carry
// `* doctest::skip(!gputest::cudaUsable())` and the suite prints, loudly, why they were skipped.
#include <string>

#include "gpu/device_query.h"

namespace dismantle::gputest {
inline bool cudaUsable() { return gpu::cudaUnavailableReason().empty(); }
}  // namespace dismantle::gputest
