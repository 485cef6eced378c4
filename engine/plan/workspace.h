#pragma once
// The workspace file (SPEC §1.6, JSON): the model and static-information files it refers to, the
// partition tree with required flags, designated and extended actions, parts fixed in the
// planner, erased relations, the partitions' names (imported from the file's structure; files
// from before have none and still open), the preprocessing parameters (version 2) and the UI's
// view settings (kept as opaque JSON text), and the tessellation a STEP / IGES model was loaded
// with (files without it load with the defaults). Saved atomically; a bad file gets an InputError naming the file and
// the problem. Version 1 files (no parameters) still open.
#include <optional>
#include <string>

#include "engine/io/load.h"
#include "engine/plan/problem_state.h"
#include "engine/preprocess/params.h"

namespace dismantle {

class Planner;

struct Workspace {
  static constexpr int kFormatVersion = 2;  // 2 added "preprocess"; 1 is still read
  std::string modelFile;
  std::string staticInfoFile;
  std::string modelHash;
  // The parameters the user set for preprocessing; absent in version 1 files.
  std::optional<PreprocessParams> params;
  // How the model was tessellated (STEP / IGES only; absent for other formats and older files).
  std::optional<Tessellation> tessellation;
  ProblemState state;
  std::string viewJson = "{}";  // view settings, owned by the UI
};

std::string encodeWorkspace(const Workspace& ws);
// partCount and the planner check that the file fits the loaded model (ids, part indices,
// designated actions that exist).
Workspace decodeWorkspace(const std::string& text, const std::string& file, const Planner& planner);

void saveWorkspace(const std::string& path, const Workspace& ws);
Workspace loadWorkspace(const std::string& path, const Planner& planner);
// Just the referenced files and the parameters (to find the model and its static information
// before a planner exists).
Workspace peekWorkspace(const std::string& path);

}  // namespace dismantle
