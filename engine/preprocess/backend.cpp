#include "engine/preprocess/backend.h"

#include <mutex>

#include "engine/core/error.h"

namespace dismantle {
namespace {

struct Registry {
  std::mutex mutex;
  std::vector<PreprocessBackend> backends;  // in registration order
};

Registry& registry() {
  static Registry r;
  return r;
}

}  // namespace

void registerPreprocessBackend(PreprocessBackend backend) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  for (PreprocessBackend& b : r.backends)
    if (b.name == backend.name) {
      b = std::move(backend);
      return;
    }
  r.backends.push_back(std::move(backend));
}

void unregisterPreprocessBackend(const std::string& name) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  std::erase_if(r.backends, [&](const PreprocessBackend& b) { return b.name == name; });
}

std::vector<std::string> registeredPreprocessBackends() {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  std::vector<std::string> names;
  for (const PreprocessBackend& b : r.backends) names.push_back(b.name);
  return names;
}

BackendChoice chooseBackend(const std::string& requested, const PreprocessStages& cpu) {
  if (requested == "cpu") return {"cpu", {}, cpu};
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  if (requested == "auto") {
    std::string why;
    for (const PreprocessBackend& b : r.backends) {
      std::string reason = b.unavailableReason ? b.unavailableReason() : std::string{};
      if (reason.empty()) return {b.name, {}, b.stages(cpu)};
      why += (why.empty() ? "" : "; ") + b.name + ": " + reason;
    }
    return {"cpu", "using the cpu backend (" + (why.empty() ? std::string("no GPU backend built in") : why) + ")", cpu};
  }
  for (const PreprocessBackend& b : r.backends)
    if (b.name == requested) {
      std::string reason = b.unavailableReason ? b.unavailableReason() : std::string{};
      if (!reason.empty()) throw Error("--backend " + requested + " is not usable: " + reason);
      return {b.name, {}, b.stages(cpu)};
    }
  throw Error("--backend " + requested + " is not available: this build has no " + requested +
              " backend (built without it); use --backend cpu or auto");
}

}  // namespace dismantle
