// The default wiring: the CPU reference stages (stages.h) and the one-call preprocess().
#include "engine/core/error.h"
#include "engine/preprocess/backend.h"
#include "engine/preprocess/pipeline.h"
#include "engine/preprocess/stages.h"

namespace dismantle {

PreprocessStages cpuStages() {
  PreprocessStages s;
  s.shrink = [](const Assembly& as, const PreprocessParams& params, TaskContext& ctx) {
    return shrinkShapes(as, params, ctx);
  };
  s.contacts = computeContacts;
  s.directions = prepareActions;
  s.blocking = computeBlockingCpu;
  s.unities = findUnities;
  return s;
}

StaticInfo preprocess(const Assembly& as, const PreprocessParams& params, TaskContext& ctx,
                      const std::string& modelHash) {
  if (std::string problem = params.validate(); !problem.empty()) throw Error("invalid parameter: " + problem);
  BackendChoice choice = chooseBackend(params.backend, cpuStages());
  if (!choice.note.empty()) ctx.warn(choice.note);
  StaticInfo info = runPipeline(as, params, ctx, modelHash, choice.stages, choice.name);
  if (!choice.note.empty()) info.warnings.insert(info.warnings.begin(), choice.note);
  return info;
}

}  // namespace dismantle
