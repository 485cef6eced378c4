#pragma once
// The real-part scale model (issue 11): N copies of real CAD assemblies (../shared/data's
// 2CylinderEngine, the beam assembly and AS1, in turn), each turned by its own rotation and laid
// out so that the boxes of neighbouring copies touch. Turned copies are new part groups (a group
// shares one rotation), so nothing of one copy's preprocessing is reused for another: it measures
// what thousands of real parts cost, which the synthetic engine's repeated groups hide.
#include <string>
#include <vector>

#include "engine/assembly/assembly.h"

namespace dismantle::samples {

// The sources, in the order copies take them.
std::vector<std::string> realScaleSources(const std::string& dataDir);

// copies copies of the given assemblies (sources[i % size] for copy i), world meshes baked.
std::vector<RawPart> realScaleParts(const std::vector<Assembly>& sources, int copies);

}  // namespace dismantle::samples
