#pragma once
// Replaying a plan on the shrunk meshes with the start of every leg counted (issues 18, 19, 21):
// each step's motion against the parts present in its context (the parent partition's parts not
// yet removed), through start_sweep_oracle.h.
#include <string>
#include <vector>

#include "engine/plan/planner.h"
#include "start_sweep_oracle.h"

namespace dismantle::test {

// The static information with the default parameters, on the CPU reference.
StaticInfo preprocessDefault(const Assembly& as, const std::string& name);

// Every part's shrunk mesh at its place (solid where its group's mesh bounds a volume).
std::vector<PlacedShape> placedShrunkShapes(const Assembly& as, const StaticInfo& info);

// The first collision of the plan's sequence ("bolt_1 (leg 0) hits plate_1"), or "".
std::string replay(const Planner& planner, const PlanResult& plan, const std::vector<PlacedShape>& shapes, double eta);

}  // namespace dismantle::test
