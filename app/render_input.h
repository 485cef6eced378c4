#pragma once
// What `dismantle render` draws (SPEC §6): FILE is a model, a static-information file or a
// workspace, opened as the workbench opens it: a workspace's model with its preprocessing
// parameters and problem, a model's static information from the cache (else preprocessed here
// with the default parameters, progress on stderr, and cached for the workbench and the next
// render), a static-information file with the model it was computed from.
#include <optional>
#include <string>
#include <vector>

#include "engine/io/load.h"
#include "engine/session/document.h"

namespace dismantle::app {

struct RenderInput {
  Document doc;     // plan set whenever there is static information
  std::string viewJson = "{}";  // a workspace's view settings (style, up axis, ground)
};

// `needPlan`: the view needs the planner (explosion, required parts, contacts, the involved
// style); a plain model is then preprocessed when nothing is cached. `fixed`: part names fixed
// for that preprocessing (and in the planner otherwise). `tolerance` (τ, SPEC §3.2; < 0 = the
// default) chooses the information of a plain model like fixed parts do; a static-information
// file or workspace keeps its own. `flatTree` (--flat-tree): the file's subassemblies are not
// partitions (Planner::collapseImported). `tessellation` (--deflection, --mesh-angle): how a STEP /
// IGES model is meshed, else a workspace's, else the defaults; it is part of the model's key, so
// information made with another is not used. Errors name the file (InputError).
RenderInput loadRenderInput(const std::string& file, bool needPlan, const std::vector<std::string>& fixed,
                            double tolerance = -1, bool flatTree = false,
                            const std::optional<Tessellation>& tessellation = std::nullopt);

}  // namespace dismantle::app
