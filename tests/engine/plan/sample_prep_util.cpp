#include "sample_prep_util.h"

#include <cstdio>
#include <map>
#include <memory>
#include <mutex>

#include "engine/core/task.h"
#include "engine/preprocess/pipeline.h"
#include "samples/builders/samples.h"

namespace dismantle::test {

const PreparedSample& preparedSample(const std::string& name, PreprocessParams params) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<PreparedSample>> cache;
  params.backend = "cpu";
  // The parameters that differ between the tests (exact bits), with the name.
  char key[160];
  std::snprintf(key, sizeof key, "%s|%a|%a|%d", name.c_str(), params.sigma, params.tolerance, params.lambda);
  std::lock_guard lock(mutex);
  auto& slot = cache[key];
  if (!slot) {
    slot = std::make_unique<PreparedSample>();
    slot->as = samples::buildSample(samples::sampleByName(name));
    NullTaskContext ctx;
    slot->info = preprocess(slot->as, params, ctx, "sample:" + name);
  }
  return *slot;
}

}  // namespace dismantle::test
