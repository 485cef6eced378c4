#pragma once
// Loading assemblies from files (engine/io is the only place that sees Coin3D, tinyobjloader,
// tinygltf and Open CASCADE). Every failure is an InputError naming the file and the problem.
#include <string>

#include "engine/assembly/assembly.h"

namespace dismantle {

struct LoadOptions {
  // Which scene-graph level is a part (Open Inventor / VRML / glTF). See engine/io/README.md.
  enum class PartLevel { Auto, Shape, TopLevel, NamedNode };
  PartLevel partLevel = PartLevel::Auto;
  std::size_t maxTriangles = 50'000'000;  // refuse larger files with a clear message
  std::size_t maxParts = 200'000;
  std::size_t maxFileBytes = std::size_t{4} << 30;  // 4 GiB
  // STEP / IGES tessellation (engine/io/step_reader.h): the largest distance between a triangle
  // and the exact surface, as a fraction of each shape's bounding-box diagonal, in (0, 0.1]; and
  // the largest angle between neighbouring facets' normals along a curved surface, in radians.
  double meshDeflection = 0.001;
  double meshAngle = 0.5;
};

// Dispatches on the extension (.iv .wrl .obj .gltf .glb .stp .step .igs .iges), checking the content matches it.
Assembly loadAssembly(const std::string& path, const LoadOptions& options = {});

}  // namespace dismantle
