#pragma once
// The disassembly problem being edited in the workbench (SPEC §2): the assembly, its static
// information when preprocessing has run, the preprocessing parameters (which carry the fixed
// parts and separators), the required parts, and — once there is static information — the
// planner holding the partition tree and every edit. The workbench changes it through its
// commands (one undo timeline, engine/session/edit_history.h) and marks it modified.
// One owner per fact (issue 14): once there is a planner, it owns what is required (its tree)
// and what is fixed for planning; `required` only seeds it, and `params` names the fixed parts
// and separators the next preprocessing run fixes.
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
  std::vector<char> required;         // per part: marked before there is a planner (it seeds it)
  std::unique_ptr<PlanSession> plan;  // null until static information is there
  std::string workspacePath;          // the workspace last saved or opened, if any
  bool modified = false;

  bool hasModel() const { return assembly != nullptr; }
  bool tessellated() const { return hasModel() && isTessellatedFormat(path); }
  int partCount() const { return assembly ? int(assembly->parts.size()) : 0; }
  const std::string& partName(int p) const { return assembly->parts[std::size_t(p)].name; }
  // Fixed as planning sees it: with a planner, fixed by preprocessing or in the planner only
  // (Planner::setPlannerFixed); before one, as the parameters name it.
  bool isFixed(int p) const {
    if (!plan) return listedFixed(p);
    return (info && std::size_t(p) < info->fixed.size() && info->fixed[std::size_t(p)]) ||
           plan->planner().state().plannerFixed[std::size_t(p)];
  }
  // Named fixed or separator in the parameters: what the next preprocessing run fixes, and what
  // a new planner starts with.
  bool listedFixed(int p) const { return contains(params.fixed, partName(p)) || isSeparator(p); }
  bool isSeparator(int p) const { return contains(params.separators, partName(p)); }
  // Inside a required partition of the planner's tree; before there is a planner, marked so.
  bool isRequired(int p) const {
    if (p < 0 || p >= partCount()) return false;
    if (plan) return plan->partRequired(p);
    return std::size_t(p) < required.size() && required[std::size_t(p)];
  }
  // Per part, isRequired: what a new planner for this document starts from.
  std::vector<char> requiredParts() const { return plan ? plan->requiredParts() : required; }

 private:
  static bool contains(const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
  }
};

}  // namespace dismantle
