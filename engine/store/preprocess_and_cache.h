#pragma once
// Preprocessing then keeping the result (SPEC §1.3): the one sequence the workbench's background
// task, `dismantle render` and `dismantle preprocess` share — run the pipeline, record which
// model file the information came from (export and plan reload the model from there), and write
// it where the next run finds it.
#include <memory>
#include <string>

#include "engine/assembly/assembly.h"
#include "engine/core/task.h"
#include "engine/preprocess/params.h"
#include "engine/preprocess/static_info.h"

namespace dismantle {

struct PreprocessedInfo {
  std::shared_ptr<StaticInfo> info;
  double seconds = 0;        // the pipeline alone, not the writing
  std::string file;          // where it was written; "" when caching failed
  std::string cacheProblem;  // why it could not be cached ("" when it was, or when `output` was given)
};

// Preprocesses `as` (loaded from `modelFile`, whose key is `modelHash`) with `params`. Without
// `output` the result goes into the user's cache (static_info_cache.h); a failure there is
// reported in `cacheProblem`, not thrown, since the information is still good for this session.
// With `output` (`preprocess -o`) it is written to that file only, and a failure throws: the
// user asked for that file. Cancelled (from `ctx`) leaves nothing written.
PreprocessedInfo preprocessAndCache(const Assembly& as, const std::string& modelFile, const std::string& modelHash,
                                    const PreprocessParams& params, TaskContext& ctx, const std::string& output = "");

}  // namespace dismantle
