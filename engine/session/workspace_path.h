#pragma once
// What a .json file is, from its first bytes: a workspace (SPEC §1.6, tagged dismantle-workspace)
// or a placed-OBJ assembly (engine/io/placed_obj.h, also .json). The workbench's Open dialog,
// its open command and `dismantle render` decide with these what to load.
#include <string>

namespace dismantle {

// A workspace rather than a model (placed-OBJ .json included).
bool isWorkspacePath(const std::string& path);
// What the Open dialog lists of .json files: workspaces and placed-OBJ assemblies.
bool isOpenableJson(const std::string& path);

}  // namespace dismantle
