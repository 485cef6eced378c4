#pragma once
// Samples preprocessed once per test binary (CPU reference): preprocessing is the slow part of the
// plan tests on samples, so every test file of the binary shares these.
#include <string>

#include "engine/assembly/assembly.h"
#include "engine/preprocess/static_info.h"

namespace dismantle::test {

struct PreparedSample {
  Assembly as;
  StaticInfo info;
};

// `params.backend` is forced to "cpu"; samples are cached per name and parameters.
const PreparedSample& preparedSample(const std::string& name, PreprocessParams params = {});

}  // namespace dismantle::test
