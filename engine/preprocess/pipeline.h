#pragma once
// The preprocessing pipeline (SPEC §3, thesis §3.2/§4.1): validates the parameters, runs the
// stages in order (shrinking → contacts → directions → blocking → unities) with progress per
// stage, collects warnings and assembles the StaticInfo. Nothing is returned (and nothing the
// caller owns is touched) unless every stage finished: a cancelled run throws Cancelled.
//
// The stages come in a PreprocessStages value, so tests can inject fakes and a backend (gpu/)
// can replace the expensive ones while the CPU reference stays the default.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "engine/assembly/assembly.h"
#include "engine/core/task.h"
#include "engine/preprocess/static_info.h"

namespace dismantle {

struct PreprocessStages {
  std::function<std::vector<Mesh>(const Assembly&, const PreprocessParams&, TaskContext&)> shrink;
  std::function<std::vector<std::pair<int, int>>(const Assembly&, double D, TaskContext&)> contacts;
  std::function<void(const Assembly&, const PreprocessParams&, StaticInfo&)> directions;
  std::function<void(const Assembly&, StaticInfo&, TaskContext&)> blocking;
  std::function<std::vector<std::pair<int, int>>(const StaticInfo&)> unities;
};

// The CPU reference stages of stages.h (defined in cpu_stages.cpp).
PreprocessStages cpuStages();

// Stage names, in order, as reported through TaskContext::progress ("2/5 contacts").
inline constexpr const char* kPipelineStages[] = {"shrinking", "contacts", "directions", "blocking", "unities"};
inline constexpr int kPipelineStageCount = 5;

// The parameters as the pipeline uses them: contactD resolved to 0.001·L when negative, and
// parts flagged fixed/separator in the assembly added by name. Throws Error when invalid.
PreprocessParams resolveParams(const Assembly& as, const PreprocessParams& params);

// Runs the given stages; info.backendUsed = backendName. Throws Error for invalid parameters,
// InputError for unknown part names, Cancelled when ctx is cancelled.
StaticInfo runPipeline(const Assembly& as, const PreprocessParams& params, TaskContext& ctx,
                       const std::string& modelHash, const PreprocessStages& stages,
                       const std::string& backendName);

// The one-call form: chooses the backend from params.backend (see backend.h), notes the choice
// in the warnings when it fell back, and runs the pipeline with it.
StaticInfo preprocess(const Assembly& as, const PreprocessParams& params, TaskContext& ctx,
                      const std::string& modelHash);

}  // namespace dismantle
