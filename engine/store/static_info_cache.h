#pragma once
// Where the workbench keeps static information between runs: in the user's cache dir
// ($XDG_CACHE_HOME/dismantle, else ~/.cache/dismantle), one file per model content hash and
// parameter set, so opening a model that was preprocessed before loads its results at once
// (issue 5), and a workspace finds the information made with the parameters it records.
#include <memory>
#include <optional>
#include <string>

#include "engine/assembly/assembly.h"
#include "engine/preprocess/params.h"
#include "engine/preprocess/static_info.h"

namespace dismantle {

// A hash of what preprocessing results depend on, from parameters as resolveParams gives them
// (D resolved, fixed names from the file added): σ, λ, α, res, D, stops, fixed parts and
// separators (as sets), user directions. Not the backend: every backend gives the same results.
std::string paramsKey(const PreprocessParams& resolved);

// Whether information made with `made` serves planning with `wanted` (both resolved): equal but
// for fixed parts and separators that `wanted` adds (issue 21: fixing a part after preprocessing
// must not cost a new run). The planner fixes the extra parts (Planner::setPlannerFixed), which
// never leave and always block; their own relations are exact where a run with them fixed would
// have filled them conservatively, so every plan stays feasible.
bool servesPlanning(const PreprocessParams& made, const PreprocessParams& wanted);

// The cache file for this model and these (resolved) parameters.
std::string staticInfoCachePath(const std::string& modelHash, const PreprocessParams& resolved);
// The most recently written cache file for this model, whatever its parameters ("" if none);
// what a plain open loads. Files of earlier builds (keyed on the model only) count too.
std::string latestStaticInfoCachePath(const std::string& modelHash);

// The cached info for this model, or null when there is none or it is unusable (stale, broken,
// for another assembly shape); `why` says which.
std::shared_ptr<StaticInfo> loadCachedStaticInfo(const std::string& file, const std::string& modelHash,
                                                 const Assembly& as, std::string& why);

// What opening a model finds computed before (the workbench's open, `dismantle render`): the
// cache entry for `params` (a workspace's) or else the latest for this model, else the file a
// workspace names (`namedInfo`) when it still matches the model and the parameters; with
// `params`, failing those, the file it names or the latest entry when it serves planning with
// them (servesPlanning). `info` null: none; `note` says why, or which parameters it was made with.
struct FoundStaticInfo {
  std::shared_ptr<StaticInfo> info;
  std::string file;  // where it came from (the cache path looked at when none)
  std::string note;
  bool fewerFixed = false;  // it serves planning only (servesPlanning); `note` says so
};
FoundStaticInfo findStaticInfo(const Assembly& as, const std::string& modelHash,
                               const std::optional<PreprocessParams>& params, const std::string& namedInfo);

// Writes freshly preprocessed information into the cache (atomically, folder created) and
// returns the file; throws dismantle::Error when it cannot.
std::string cacheStaticInfo(const std::string& modelHash, const StaticInfo& info);

}  // namespace dismantle
