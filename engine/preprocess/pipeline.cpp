// The preprocessing pipeline (thesis §3.2, §4.1): stages in order, progress per stage, warnings.
#include "engine/preprocess/pipeline.h"

#include <mutex>
#include <set>

#include "engine/core/error.h"
#include "engine/preprocess/directions.h"

namespace dismantle {
namespace {

// Forwards to the caller's context, labelling progress with the pipeline's stage ("2/5
// contacts") whatever the stage calls itself, and keeping a copy of every warning for the file.
class StageContext : public TaskContext {
 public:
  explicit StageContext(TaskContext& outer) : outer_(outer) {}
  void begin(int index) {
    label_ = std::to_string(index + 1) + "/" + std::to_string(kPipelineStageCount) + " " + kPipelineStages[index];
    outer_.progress(0.0, label_);
  }
  void end() { outer_.progress(1.0, label_); }
  void progress(double fraction, std::string_view) override { outer_.progress(fraction, label_); }
  bool cancelled() const override { return outer_.cancelled(); }
  void warn(std::string message) override {
    {
      std::lock_guard lock(mutex_);
      warnings_.push_back(message);
    }
    outer_.warn(std::move(message));
  }
  std::vector<std::string> takeWarnings() {
    std::lock_guard lock(mutex_);
    return std::move(warnings_);
  }

 private:
  TaskContext& outer_;
  std::string label_;
  std::mutex mutex_;
  std::vector<std::string> warnings_;
};

// i < j < n, strictly ascending: what the planner and the store assume of contacts and unities.
void checkPairs(const std::vector<std::pair<int, int>>& pairs, int n, const char* what) {
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto [i, j] = pairs[k];
    if (i < 0 || i >= j || j >= n || (k > 0 && pairs[k - 1] >= pairs[k]))
      throw Error(std::string("internal error: the ") + what + " stage returned pair (" + std::to_string(i) + ", " +
                  std::to_string(j) + ") out of order or range");
  }
}

void requireStages(const PreprocessStages& s) {
  if (!s.shrink || !s.contacts || !s.directions || !s.blocking || !s.unities)
    throw Error("internal error: a preprocessing stage is missing");
}

}  // namespace

PreprocessParams resolveParams(const Assembly& as, const PreprocessParams& params) {
  if (std::string problem = params.validate(); !problem.empty()) throw Error("invalid parameter: " + problem);
  PreprocessParams used = params;
  if (used.contactD < 0) used.contactD = 0.001 * as.diameter;  // SPEC §3 default D = 0.001·L
  used.tolerance = used.toleranceFor(as.diameter);  // SPEC §3.2 default τ
  auto addName = [](std::vector<std::string>& names, const std::string& name) {
    for (const std::string& n : names)
      if (n == name) return;
    names.push_back(name);
  };
  for (const Part& p : as.parts) {
    if (p.separator)
      addName(used.separators, p.name);
    else if (p.fixed)
      addName(used.fixed, p.name);
  }
  return used;
}

StaticInfo runPipeline(const Assembly& as, const PreprocessParams& params, TaskContext& ctx,
                       const std::string& modelHash, const PreprocessStages& stages, const std::string& backendName) {
  requireStages(stages);
  StaticInfo info;
  info.params = resolveParams(as, params);
  if (!(as.diameter > 0) || as.parts.empty()) throw InputError(as.file, "the assembly has no extent (L = 0)");
  resolveFixedParts(as, info.params);  // unknown names fail now, before any expensive work
  info.modelHash = modelHash;
  info.modelFile = as.file;
  info.backendUsed = backendName;
  info.diameter = as.diameter;
  info.delta = as.diameter / info.params.stops;  // Δ = L / n (§3.3.5.3)
  info.partNames.reserve(as.parts.size());
  for (const Part& p : as.parts) {
    info.partNames.push_back(p.name);
    info.partGroups.push_back(p.group);
  }
  const int n = static_cast<int>(as.parts.size());

  StageContext stage(ctx);
  stage.begin(0);
  info.shrunkShapes = stages.shrink(as, info.params, stage);
  if (info.shrunkShapes.size() != as.groups.size())
    throw Error("internal error: shrinking returned " + std::to_string(info.shrunkShapes.size()) + " shapes for " +
                std::to_string(as.groups.size()) + " part groups");
  stage.throwIfCancelled();
  stage.end();

  stage.begin(1);
  info.contacts = stages.contacts(as, info.params.contactD, stage);
  checkPairs(info.contacts, n, "contacts");
  stage.throwIfCancelled();
  stage.end();

  stage.begin(2);
  stages.directions(as, info.params, info);
  if (info.actions.size() != as.parts.size() || info.fixed.size() != as.parts.size() ||
      info.separator.size() != as.parts.size())
    throw Error("internal error: the directions stage did not prepare every part");
  stage.end();

  stage.begin(3);
  stages.blocking(as, info, stage);
  stage.throwIfCancelled();
  stage.end();

  stage.begin(4);
  info.unities = stages.unities(info);
  checkPairs(info.unities, n, "unities");
  // A movable part in a unity with a fixed part is fused into the base for good: say so, since
  // it is usually a sign of a missing direction or of parts that interpenetrate (issue 18).
  for (const auto& [i, j] : info.unities)
    if (info.fixed[i] != info.fixed[j]) {
      const int movable = info.fixed[i] ? j : i, base = info.fixed[i] ? i : j;
      stage.warn("part '" + as.parts[movable].name + "' cannot be separated from the fixed part '" +
                 as.parts[base].name + "' by any evaluated action: it stays with it (a unity, SPEC 3.9)");
    }
  stage.throwIfCancelled();
  stage.end();

  info.warnings = stage.takeWarnings();
  return info;
}

}  // namespace dismantle
