#pragma once
// Where the workbench keeps static information between runs: one file per model content hash in
// the user's cache dir ($XDG_CACHE_HOME/dismantle, else ~/.cache/dismantle), so opening a model
// that was preprocessed before loads its results at once (issue 5).
#include <memory>
#include <string>

#include "engine/assembly/assembly.h"
#include "engine/preprocess/static_info.h"

namespace dismantle::ui {

std::string staticInfoCachePath(const std::string& modelHash);

// The cached info for this model, or null when there is none or it is unusable (stale, broken,
// for another assembly shape); `why` says which.
std::shared_ptr<StaticInfo> loadCachedStaticInfo(const std::string& file, const std::string& modelHash,
                                                 const Assembly& as, std::string& why);

}  // namespace dismantle::ui
