#include "engine/plan/plan_json.h"

#include <nlohmann/json.hpp>

#include "engine/core/error.h"
#include "engine/plan/plan_text.h"

namespace dismantle {
namespace {

nlohmann::json vec(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

const char* typeName(ActionType t) {
  switch (t) {
    case ActionType::Singular: return "singular";
    case ActionType::Dual: return "dual";
    case ActionType::Extended: return "extended";
  }
  return "?";
}

nlohmann::json partNames(const PartitionTree& tree, const Assembly& as, int x) {
  nlohmann::json names = nlohmann::json::array();
  for (int q : tree.node(x).parts) names.push_back(as.parts[q].name);
  return names;
}

}  // namespace

nlohmann::json actionKeyJson(const ActionKey& k) {
  nlohmann::json j{{"type", typeName(k.type)}};
  if (k.type == ActionType::Singular) j["dir"] = {k.q[0] * 1e-9, k.q[1] * 1e-9, k.q[2] * 1e-9};
  if (k.type == ActionType::Dual) {
    j["primary"] = {k.q[0] * 1e-9, k.q[1] * 1e-9, k.q[2] * 1e-9};
    j["secondary"] = {k.q[3] * 1e-9, k.q[4] * 1e-9, k.q[5] * 1e-9};
  }
  j["key"] = k.q;  // exact identity (directions ×1e9, rounded)
  return j;
}

ActionKey actionKeyFromJson(const nlohmann::json& j) {
  ActionKey k;
  const std::string t = j.at("type").get<std::string>();
  if (t == "singular") k.type = ActionType::Singular;
  else if (t == "dual") k.type = ActionType::Dual;
  else if (t == "extended") k.type = ActionType::Extended;
  else throw Error("unknown action type '" + t + "'");
  const auto q = j.at("key");
  if (!q.is_array() || q.size() != 6) throw Error("action key must have 6 numbers");
  for (int i = 0; i < 6; ++i) k.q[i] = q[i].get<std::int64_t>();
  return k;
}

nlohmann::json stepInterferenceJson(const StepInterference& x, double tolerance, const Assembly& as) {
  auto name = [&](int part) { return part >= 0 ? nlohmann::json(as.parts[std::size_t(part)].name) : nlohmann::json(nullptr); };
  return {{"interference", x.depth},
          {"interference_with", name(x.withPart)},
          {"interference_part", name(x.movingPart)},
          {"within_tolerance", !(x.depth > tolerance)}};
}

nlohmann::json chosenActionJson(const ChosenAction& a, double delta, bool withDistance) {
  nlohmann::json j{{"type", typeName(a.type)}};
  double distance = a.exitDistance;
  switch (a.type) {
    case ActionType::Singular:
      j["dir"] = vec(a.dir);
      j["sample"] = a.sample;
      j["sample_dir"] = vec(a.sampleDir);
      break;
    case ActionType::Dual:
      j["primary"] = vec(a.primary);
      j["secondary"] = vec(a.secondary);
      j["stop"] = a.stop;
      distance = a.stop * delta;  // SPEC §6: a dual action's distance is its stop times Δ
      break;
    case ActionType::Extended: {
      nlohmann::json path = nlohmann::json::array();
      distance = 0;
      for (std::size_t k = 0; k < a.legs.size(); ++k) {
        path.push_back(vec(a.legs[k]));
        if (k + 1 < a.legs.size()) distance += a.legs[k].norm();
      }
      j["path"] = path;
      break;
    }
  }
  j["exit_distance"] = a.exitDistance;
  if (withDistance) j["distance"] = distance;
  return j;
}

nlohmann::json planJson(const PlanResult& plan, const PartitionTree& tree, const Assembly& as, double delta) {
  nlohmann::json j;
  j["solved"] = plan.solved;
  std::map<int, const SequenceStep*> step;
  for (const SequenceStep& s : plan.sequence) step[s.partition] = &s;
  j["phases"] = nlohmann::json::array();
  for (const auto& phase : plan.phases) {
    nlohmann::json actors = nlohmann::json::array();
    for (int x : phase)
      actors.push_back({{"partition", x}, {"parts", partNames(tree, as, x)},
                        {"action", chosenActionJson(step.at(x)->action, delta, false)}});
    j["phases"].push_back({{"actors", actors}});
  }
  j["layers"] = plan.layers;
  // Issue 17: a step that takes required parts out with the parts they cannot be separated from.
  std::map<int, const InseparableSet*> inseparableAt;
  for (const InseparableSet& s : plan.inseparable) inseparableAt[s.target] = &s;
  j["sequence"] = nlohmann::json::array();
  for (const SequenceStep& s : plan.sequence) {
    nlohmann::json st{{"partition", s.partition},
                      {"parts", partNames(tree, as, s.partition)},
                      {"phase", s.phase},
                      {"layer", s.layer},
                      {"dependencies", s.dependencies},
                      {"action", chosenActionJson(s.action, delta, true)}};
    if (!tree.node(s.partition).name.empty()) st["name"] = tree.node(s.partition).name;  // the file's subassembly
    if (auto it = inseparableAt.find(s.partition); it != inseparableAt.end()) {
      st["inseparable"] = true;
      st["note"] = inseparableSentence(*it->second, tree, as);
    }
    j["sequence"].push_back(std::move(st));
  }
  j["inseparable"] = nlohmann::json::array();
  for (const InseparableSet& s : plan.inseparable) {
    nlohmann::json required = nlohmann::json::array(), together = nlohmann::json::array();
    for (int r : s.required) required.push_back(partitionName(tree, as, r));
    for (int q : s.together) together.push_back(as.parts[q].name);
    j["inseparable"].push_back({{"partition", s.target},
                                {"required", required},
                                {"parts", together},
                                {"stuck", s.stuck},
                                {"sentence", inseparableSentence(s, tree, as)}});
  }
  // Issue 21: the file's subassemblies that could not leave as one and were planned dissolved.
  j["dissolved"] = nlohmann::json::array();
  for (const DissolvedPartition& d : plan.dissolved) {
    nlohmann::json parts = nlohmann::json::array();
    for (int q : d.parts) parts.push_back(as.parts[q].name);
    j["dissolved"].push_back({{"partition", d.partition}, {"name", d.name}, {"parts", parts}, {"sentence", dissolvedSentence(d)}});
  }
  j["problems"] = nlohmann::json::array();
  for (const Problem& p : plan.problems) {
    nlohmann::json per = nlohmann::json::array();
    for (const auto& a : p.perAction) per.push_back({{"action", actionKeyJson(a.key)}, {"blockers", a.blockers}});
    nlohmann::json pj{{"partition", p.partition},
                      {"parts", partNames(tree, as, p.partition)},
                      {"reason", p.reason},
                      {"sentence", problemSentence(p, tree, as)},
                      {"blockers", p.blockers},
                      {"fixed_blockers", p.fixedBlockers},
                      {"per_action", per}};
    if (p.mostBlocking >= 0) pj["most_blocking"] = {{"partition", p.mostBlocking}, {"actions", p.mostBlockingCount}};
    if (p.freedAction)
      pj["freed_by_removing"] = {{"partitions", p.freedByRemoving},
                                 {"action", actionKeyJson(*p.freedAction)},
                                 {"fusing_frees_too", p.freedByFusing}};
    j["problems"].push_back(std::move(pj));
  }
  // Issue 12: subassemblies that would leave as one ("parts": every part of the fused set,
  // "fuse": the partitions to fuse, the stuck one first; "detach": the stuck one stays and leaves
  // once the fused set is out).
  j["suggestions"] = nlohmann::json::array();
  for (const FusionSuggestion& s : plan.suggestions) {
    const std::vector<int> fuse = s.fused();
    nlohmann::json parts = nlohmann::json::array(), frees = nlohmann::json::array();
    for (int x : fuse)
      for (const auto& name : partNames(tree, as, x)) parts.push_back(name);
    for (int x : s.frees)
      for (const auto& name : partNames(tree, as, x)) frees.push_back(name);
    nlohmann::json action = actionKeyJson(s.key);
    action[s.key.type == ActionType::Singular ? "sample" : "stop"] = s.k;
    j["suggestions"].push_back({{"stuck", s.stuck}, {"fuse", fuse}, {"parts", parts}, {"action", action},
                                {"frees", frees}, {"contact_connected", s.connected}, {"detach", s.detach}});
  }
  j["peeled"] = plan.peeledCount();
  nlohmann::json peeling = nlohmann::json::array();
  for (const PeelingPhase& ph : plan.peeling) {
    nlohmann::json ids = nlohmann::json::array();
    for (const Actor& a : ph.actors) ids.push_back(a.partition);
    peeling.push_back(ids);
  }
  j["peeling"] = peeling;
  return j;
}

}  // namespace dismantle
