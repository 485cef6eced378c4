// Workspace save / open (SPEC §1.6, §8): the engine's workspace file holds the problem, every
// edit and the preprocessing parameters; the view (style, camera, up axis, ground, focus partition) rides
// along as the UI's opaque JSON. Saving is atomic (temporary file, then rename), so a failed save
// never damages the previous file. Opening a workspace opens its model with its parameters; the
// edits are applied once the static information is there (from the cache entry for those
// parameters, the file the workspace names, or a fresh preprocessing run with them).
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/plan/workspace.h"
#include "engine/session/workspace_path.h"
#include "ui/plan/focus.h"
#include "ui/workbench/workbench.h"

namespace dismantle::ui {

std::string Workbench::viewJson() const {
  nlohmann::json j;
  j["style"] = styleName(style_);
  j["up"] = upAxisName(upAxis_);
  j["ground"] = showGround_;
  j["camera"] = {{"target", {camera_.target.x(), camera_.target.y(), camera_.target.z()}},
                 {"yaw", camera_.yaw},
                 {"pitch", camera_.pitch},
                 {"distance", camera_.distance}};
  j["focus"] = focus_;  // the focus partition (§4.2.2): a partition id of the saved tree
  j["look"] = nlohmann::json::parse(lookJson());
  return j.dump();
}

void Workbench::applyViewJson(const std::string& text) {
  const auto j = nlohmann::json::parse(text, nullptr, false);
  if (!j.is_object()) return;  // the view is a convenience: a bad one is ignored, never fatal
  RenderStyle s;
  if (j.contains("style") && j["style"].is_string() && parseStyle(j["style"].get<std::string>(), s)) style_ = s;
  if (j.contains("ground") && j["ground"].is_boolean()) setGround(j["ground"].get<bool>());
  if (j.contains("look") && j["look"].is_object()) applyLookJson(j["look"].dump());
  UpAxis up;
  if (j.contains("up") && j["up"].is_string() && parseUpAxis(j["up"].get<std::string>(), up)) setUpAxis(up);
  if (j.contains("camera") && j["camera"].is_object()) {
    const auto& c = j["camera"];
    try {
      const auto t = c.at("target");
      camera_.target = Eigen::Vector3f(t.at(0).get<float>(), t.at(1).get<float>(), t.at(2).get<float>());
      camera_.yaw = c.at("yaw").get<float>();
      camera_.pitch = c.at("pitch").get<float>();
      camera_.distance = std::max(c.at("distance").get<float>(), 1e-5f);
      fitPending_ = false;
    } catch (const std::exception&) {
    }
  }
  if (j.contains("focus") && j["focus"].is_number_integer() && doc_.plan &&
      focusable(doc_.plan->planner().tree(), j["focus"].get<int>())) {
    focus_ = j["focus"].get<int>();
    focusTrail_ = focusPath();
    sceneDirty_ = true;
  }
}

Workspace Workbench::currentWorkspace() const {
  Workspace ws;
  ws.modelFile = std::filesystem::absolute(doc_.path).lexically_normal().string();
  ws.staticInfoFile = staticInfoFile_;
  ws.modelHash = doc_.modelHash;
  ws.params = doc_.params;  // as set in the Preprocessing panel (and fixed/separator marks)
  if (doc_.tessellated()) ws.tessellation = doc_.tessellation;  // reopening meshes it the same way
  ws.state = doc_.plan->planner().state();
  ws.viewJson = viewJson();
  return ws;
}

bool Workbench::saveWorkspaceAs(const std::string& path) {
  if (!doc_.plan) {
    log(LogEntry::Level::Error, "save: nothing to save before preprocessing has produced static information");
    return false;
  }
  const Workspace ws = currentWorkspace();
  try {
    saveWorkspace(path, ws);
  } catch (const std::exception& e) {
    log(LogEntry::Level::Error, std::string("save: ") + e.what());
    return false;
  }
  doc_.workspacePath = path;
  doc_.modified = false;
  history_.markSaved();
  settings_.addRecent(path);
  log(LogEntry::Level::Info, "saved workspace " + path);
  return true;
}

void Workbench::applyPendingWorkspace() {
  const std::string path = std::move(pendingWorkspace_);
  pendingWorkspace_.clear();
  try {
    const Workspace ws = loadWorkspace(path, doc_.plan->planner());
    if (!ws.modelHash.empty() && ws.modelHash != doc_.modelHash)
      log(LogEntry::Level::Warning, path + ": the model changed since the workspace was saved");
    doc_.plan->planner().setState(ws.state);
    applyViewJson(ws.viewJson);
    doc_.workspacePath = path;
    doc_.modified = false;
    history_.clear();  // the workspace as opened is where undo stops
    log(LogEntry::Level::Info, "workspace " + path + " applied");
  } catch (const std::exception& e) {
    // The model stays open without the edits; the file on disk is untouched.
    log(LogEntry::Level::Error, e.what());
  }
}

}  // namespace dismantle::ui
