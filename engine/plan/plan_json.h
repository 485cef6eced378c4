#pragma once
// The plan as SPEC §6's JSON (`plan --json`): {"solved", "phases":[{"actors":[{"partition",
// "parts", "action"}]}], "layers", "sequence":[{"partition","parts","phase","action":{…,
// "distance"}}], "problems":[{"partition","reason","blockers"}]} plus extra fields (never renamed):
// issue 17's "inseparable" (per set: "partition", "required", "parts", "sentence"; its step has
// "inseparable": true and the sentence as "note") and per problem "sentence", "per_action",
// "most_blocking", "freed_by_removing".
#include <nlohmann/json_fwd.hpp>

#include "engine/assembly/assembly.h"
#include "engine/plan/interference.h"
#include "engine/plan/partition_tree.h"

namespace dismantle {

nlohmann::json actionKeyJson(const ActionKey& k);
ActionKey actionKeyFromJson(const nlohmann::json& j);  // throws nlohmann or Error on bad input
nlohmann::json chosenActionJson(const ChosenAction& a, double delta, bool withDistance);
// One step's interference with the original meshes (SPEC §3.2): "interference" (model units),
// "interference_with" / "interference_part" (names or null), "within_tolerance" (τ = +inf: off).
nlohmann::json stepInterferenceJson(const StepInterference& x, double tolerance, const Assembly& as);
nlohmann::json planJson(const PlanResult& plan, const PartitionTree& tree, const Assembly& as, double delta);

}  // namespace dismantle
