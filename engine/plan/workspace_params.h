#pragma once
// The preprocessing parameters inside a workspace file (SPEC §1.3, §1.6; workspace version 2):
// what the user set in the Preprocessing panel — σ, λ, α, res, D, stops, fixed parts and
// separators, user directions, backend — so reopening the workspace preprocesses (or finds the
// cached static information) the same way. JSON with stable names; a bad value is an Error.
#include <nlohmann/json_fwd.hpp>

#include "engine/preprocess/params.h"

namespace dismantle {

nlohmann::json paramsToJson(const PreprocessParams& p);
// Missing fields keep their defaults; wrong types, non-finite or out-of-range values throw Error.
PreprocessParams paramsFromJson(const nlohmann::json& j);

}  // namespace dismantle
