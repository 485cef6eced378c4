#include "engine/plan/workspace.h"

#include <nlohmann/json.hpp>

#include "engine/core/error.h"
#include "engine/plan/peeling.h"
#include "engine/plan/plan_json.h"
#include "engine/plan/planner.h"
#include "engine/plan/workspace_params.h"
#include "engine/store/atomic_file.h"

namespace dismantle {
namespace {

using nlohmann::json;

json vec(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
Vec3 toVec(const json& j) {
  if (!j.is_array() || j.size() != 3) throw Error("a vector must have 3 numbers");
  Vec3 v(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
  if (!v.allFinite()) throw Error("a vector has a non-finite number");
  return v;
}

constexpr std::size_t kMaxWorkspaceBytes = 512u << 20;
constexpr std::size_t kMaxPartitionName = 4096;

// The header every version shares: format tag, version, referenced files, parameters.
void decodeHeader(const json& j, Workspace& ws) {
  if (!j.is_object() || j.value("format", "") != "dismantle-workspace") throw Error("not a dismantle workspace");
  const int version = j.at("version").get<int>();
  if (version < 1 || version > Workspace::kFormatVersion)
    throw Error("workspace version " + std::to_string(version) + " is not supported (this build reads 1 to " +
                std::to_string(Workspace::kFormatVersion) + ")");
  ws.modelFile = j.value("model", "");
  ws.staticInfoFile = j.value("static_info", "");
  ws.modelHash = j.value("model_hash", "");
  if (j.contains("preprocess")) ws.params = paramsFromJson(j.at("preprocess"));
  if (j.contains("tessellation")) {
    const json& t = j.at("tessellation");
    if (!t.is_object()) throw Error("tessellation must be an object");
    Tessellation m;
    m.deflection = t.value("deflection", m.deflection);
    m.angle = t.value("angle", m.angle);
    if (const std::string problem = m.problem(); !problem.empty()) throw Error(problem);
    ws.tessellation = m;
  }
}

}  // namespace

std::string encodeWorkspace(const Workspace& ws) {
  json j;
  j["format"] = "dismantle-workspace";
  j["version"] = Workspace::kFormatVersion;
  j["model"] = ws.modelFile;
  j["static_info"] = ws.staticInfoFile;
  j["model_hash"] = ws.modelHash;
  if (ws.params) j["preprocess"] = paramsToJson(*ws.params);
  if (ws.tessellation) j["tessellation"] = {{"deflection", ws.tessellation->deflection}, {"angle", ws.tessellation->angle}};
  j["part_count"] = ws.state.tree.partCount();
  j["node_count"] = ws.state.tree.nodes().size();
  json parts = json::array();
  for (const PartitionNode& n : ws.state.tree.nodes()) {
    if (!n.alive) continue;
    json p{{"id", n.id}, {"parent", n.parent}, {"children", n.children}};
    if (n.required) p["required"] = true;
    if (!n.name.empty()) p["name"] = n.name;
    if (n.designated) {
      json d = actionKeyJson(n.designated->key);
      if (n.designated->sample) d["sample"] = *n.designated->sample;
      if (n.designated->stop) d["stop"] = *n.designated->stop;
      p["designated"] = d;
    }
    if (n.extendedLegs) {
      json legs = json::array();
      for (const Vec3& v : *n.extendedLegs) legs.push_back(vec(v));
      p["extended"] = {{"legs", legs}, {"blockers", n.extendedBlockers}};
    }
    parts.push_back(p);
  }
  j["partitions"] = parts;
  json fixed = json::array();
  for (std::size_t i = 0; i < ws.state.plannerFixed.size(); ++i)
    if (ws.state.plannerFixed[i]) fixed.push_back(i);
  j["planner_fixed"] = fixed;
  json erased = json::array();
  for (const ErasedRelation& e : ws.state.erased)
    erased.push_back({{"part", e.part}, {"action", actionKeyJson(e.key)}, {"blocker", e.blocker}});
  j["erased"] = erased;
  json view = json::parse(ws.viewJson.empty() ? "{}" : ws.viewJson, nullptr, false);
  j["view"] = view.is_discarded() ? json::object() : view;
  return j.dump(1) + "\n";
}

Workspace decodeWorkspace(const std::string& text, const std::string& file, const Planner& planner) {
  Workspace ws;
  try {
    const json j = json::parse(text);
    decodeHeader(j, ws);
    const int n = static_cast<int>(planner.assembly().parts.size());
    if (j.at("part_count").get<int>() != n)
      throw Error("workspace is for " + std::to_string(j.at("part_count").get<int>()) + " parts, the model has " +
                  std::to_string(n));
    const std::size_t nodeCount = j.at("node_count").get<std::size_t>();
    if (nodeCount < static_cast<std::size_t>(n) + 1 || nodeCount > 4 * static_cast<std::size_t>(n) + 16)
      throw Error("implausible node_count");
    std::vector<PartitionNode> nodes(nodeCount);
    for (const json& p : j.at("partitions")) {
      const int id = p.at("id").get<int>();
      if (id < 0 || static_cast<std::size_t>(id) >= nodeCount) throw Error("partition id " + std::to_string(id) + " out of range");
      PartitionNode& nd = nodes[id];
      if (nd.alive) throw Error("partition " + std::to_string(id) + " appears twice");
      nd.alive = true;
      nd.id = id;
      nd.parent = p.at("parent").get<int>();
      nd.children = p.at("children").get<std::vector<int>>();
      nd.required = p.value("required", false);
      nd.name = p.value("name", "");  // absent before issue 21 (and for partitions the user made)
      if (nd.name.size() > kMaxPartitionName) throw Error("partition " + std::to_string(id) + " has a name that is too long");
      if (p.contains("designated")) {
        const json& d = p["designated"];
        Designation des{actionKeyFromJson(d), std::nullopt, std::nullopt};
        if (d.contains("sample")) des.sample = d["sample"].get<int>();
        if (d.contains("stop")) des.stop = d["stop"].get<int>();
        nd.designated = des;
      }
      if (p.contains("extended")) {
        std::vector<Vec3> legs;
        for (const json& v : p["extended"].at("legs")) legs.push_back(toVec(v));
        if (legs.empty()) throw Error("extended motion of partition " + std::to_string(id) + " has no legs");
        nd.extendedLegs = legs;
        nd.extendedBlockers = p["extended"].at("blockers").get<std::vector<int>>();
        for (int q : nd.extendedBlockers)
          if (q < 0 || q >= n) throw Error("extended blocker " + std::to_string(q) + " is not a part");
        std::sort(nd.extendedBlockers.begin(), nd.extendedBlockers.end());
      }
    }
    ws.state.tree = PartitionTree::fromNodes(n, std::move(nodes));
    ws.state.plannerFixed.assign(n, false);
    for (int i : j.at("planner_fixed").get<std::vector<int>>()) {
      if (i < 0 || i >= n) throw Error("planner_fixed part " + std::to_string(i) + " out of range");
      ws.state.plannerFixed[i] = true;
    }
    for (const json& e : j.at("erased")) {
      ErasedRelation r{e.at("part").get<int>(), actionKeyFromJson(e.at("action")), e.at("blocker").get<int>()};
      if (r.part < 0 || r.part >= n || r.blocker < 0 || r.blocker >= n) throw Error("erased relation names no part");
      ws.state.erased.push_back(r);
    }
    std::sort(ws.state.erased.begin(), ws.state.erased.end());
    ws.state.erased.erase(std::unique(ws.state.erased.begin(), ws.state.erased.end()), ws.state.erased.end());
    // Designated actions must exist for their partitions in this model's static information.
    PeelingRun check(planner.index(), ws.state);
    for (const PartitionNode& nd : ws.state.tree.nodes()) {
      if (!nd.alive || !nd.designated) continue;
      const auto keys = check.actionKeys(nd.id);
      if (std::find(keys.begin(), keys.end(), nd.designated->key) == keys.end())
        throw Error("partition " + std::to_string(nd.id) + " designates an action it does not have");
      const int res = planner.info().params.res;
      if (nd.designated->sample && (*nd.designated->sample < 0 || *nd.designated->sample >= res * res))
        throw Error("partition " + std::to_string(nd.id) + " designates a sample out of range");
      if (nd.designated->stop && (*nd.designated->stop < 0 || *nd.designated->stop >= planner.info().params.stops))
        throw Error("partition " + std::to_string(nd.id) + " designates a stop out of range");
    }
    ws.viewJson = j.contains("view") ? j["view"].dump() : "{}";
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(file, std::string("bad workspace: ") + e.what());
  }
  return ws;
}

void saveWorkspace(const std::string& path, const Workspace& ws) { store::writeFileAtomically(path, encodeWorkspace(ws)); }

Workspace loadWorkspace(const std::string& path, const Planner& planner) {
  return decodeWorkspace(store::readWholeFile(path, kMaxWorkspaceBytes), path, planner);
}

Workspace peekWorkspace(const std::string& path) {
  const std::string text = store::readWholeFile(path, kMaxWorkspaceBytes);
  if (text.empty()) throw InputError(path, "empty file (neither a workspace nor static information)");
  Workspace ws;
  try {
    decodeHeader(json::parse(text), ws);
  } catch (const std::exception& e) {
    throw InputError(path, std::string("bad workspace: ") + e.what());
  }
  return ws;
}

}  // namespace dismantle
