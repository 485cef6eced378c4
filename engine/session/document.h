#pragma once
// The disassembly problem being edited in the workbench (SPEC §2): the assembly, its static
// information when preprocessing has run, the preprocessing parameters (which carry the fixed
// parts and separators), the required parts, and — once there is static information — the
// planner holding the partition tree and every edit. The workbench changes it through its
// commands and marks it modified.
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "engine/assembly/assembly.h"
#include "engine/io/load.h"
#include "engine/preprocess/params.h"
#include "engine/preprocess/static_info.h"
#include "engine/session/plan_session.h"

namespace dismantle {

struct Document {
  std::string path;       // the model (or workspace) file
  std::string modelHash;  // the model's key: content hash and tessellation (engine/io/model_key.h)
  Tessellation tessellation;  // how a STEP / IGES model was meshed (ignored for other formats)
  std::shared_ptr<const Assembly> assembly;
  std::shared_ptr<const StaticInfo> info;  // null until preprocessed
  PreprocessParams params;
  std::vector<char> required;         // per part: mirrors the planner's required partitions once it exists
  std::unique_ptr<PlanSession> plan;  // null until static information is there
  std::string workspacePath;          // the workspace last saved or opened, if any
  bool modified = false;

  bool hasModel() const { return assembly != nullptr; }
  bool tessellated() const { return hasModel() && isTessellatedFormat(path); }
  int partCount() const { return assembly ? int(assembly->parts.size()) : 0; }
  const std::string& partName(int p) const { return assembly->parts[std::size_t(p)].name; }
  // Fixed for preprocessing, by the static information, or in the planner only.
  bool isFixed(int p) const {
    return contains(params.fixed, partName(p)) || isSeparator(p) ||
           (info && std::size_t(p) < info->fixed.size() && info->fixed[std::size_t(p)]) ||
           (plan && plan->planner().state().plannerFixed[std::size_t(p)]);
  }
  bool isSeparator(int p) const { return contains(params.separators, partName(p)); }
  bool isRequired(int p) const { return p >= 0 && p < int(required.size()) && required[std::size_t(p)]; }

 private:
  static bool contains(const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
  }
};

}  // namespace dismantle
