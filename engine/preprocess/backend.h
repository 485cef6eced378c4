#pragma once
// Preprocessing backends (ARCHITECTURE.md practice 1): the CPU reference is always there; a
// backend such as CUDA registers itself at start-up and replaces the stages it implements.
// engine/ never depends on CUDA: gpu/ provides a registration function (e.g.
// dismantle::gpu::registerCudaBackend()) that app/main.cpp calls when DISMANTLE_HAS_CUDA is
// defined, and that function calls registerPreprocessBackend.
#include <functional>
#include <string>
#include <vector>

#include "engine/preprocess/pipeline.h"

namespace dismantle {

struct PreprocessBackend {
  std::string name;  // "cuda"
  // Empty when usable now; otherwise why not ("no CUDA device", "driver too old").
  std::function<std::string()> unavailableReason;
  // The stages to run: the CPU reference with this backend's replacements.
  std::function<PreprocessStages(const PreprocessStages& cpu)> stages;
};

// Registers (or replaces, by name) a backend. Thread-safe; usually called once from main().
void registerPreprocessBackend(PreprocessBackend backend);
void unregisterPreprocessBackend(const std::string& name);  // for tests
std::vector<std::string> registeredPreprocessBackends();

struct BackendChoice {
  std::string name;      // "cpu" or a registered backend's name
  std::string note;      // why auto fell back to cpu; empty otherwise
  PreprocessStages stages;
};

// requested: "auto" (the first usable registered backend, else cpu with a note), "cpu", or a
// backend name ("cuda"), which is an Error when it is not built in or not usable now.
// cpu: the reference stages (cpuStages() in production, fakes in tests).
BackendChoice chooseBackend(const std::string& requested, const PreprocessStages& cpu);

}  // namespace dismantle
