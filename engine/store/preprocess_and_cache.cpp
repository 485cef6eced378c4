#include "engine/store/preprocess_and_cache.h"

#include <chrono>
#include <filesystem>

#include "engine/preprocess/pipeline.h"
#include "engine/store/static_info_cache.h"
#include "engine/store/static_info_file.h"

namespace dismantle {

PreprocessedInfo preprocessAndCache(const Assembly& as, const std::string& modelFile, const std::string& modelHash,
                                    const PreprocessParams& params, TaskContext& ctx, const std::string& output) {
  PreprocessedInfo out;
  const auto t0 = std::chrono::steady_clock::now();
  out.info = std::make_shared<StaticInfo>(preprocess(as, params, ctx, modelHash));
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.info->modelFile = std::filesystem::absolute(modelFile).lexically_normal().string();
  ctx.throwIfCancelled();  // a cancel that came after the last stage still writes nothing
  if (!output.empty()) {
    writeStaticInfo(output, *out.info);
    out.file = output;
    return out;
  }
  try {
    out.file = cacheStaticInfo(modelHash, *out.info);
  } catch (const std::exception& e) {
    out.cacheProblem = std::string("cannot cache static information: ") + e.what();
  }
  return out;
}

}  // namespace dismantle
