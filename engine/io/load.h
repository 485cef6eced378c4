#pragma once
// Loading assemblies from files (engine/io is the only place that sees Coin3D, tinyobjloader,
// tinygltf and Open CASCADE). Every failure is an InputError naming the file and the problem.
#include <string>

#include "engine/assembly/assembly.h"
#include "engine/core/task.h"

namespace dismantle {

// STEP / IGES tessellation (engine/io/step_reader.h): the largest distance between a triangle and
// the exact surface, as a fraction of each shape's bounding-box diagonal, in (0, 0.1]; and the
// largest angle between neighbouring facets' normals along a curved surface, in radians, in
// (0, 1.5]. Part of the model's key (engine/io/model_key.h): other values, other meshes.
struct Tessellation {
  double deflection = 0.001;
  double angle = 0.5;
  // "" when both are in range, else what is wrong (in words, without the option names).
  std::string problem() const;
  friend bool operator==(const Tessellation&, const Tessellation&) = default;
};

struct LoadOptions {
  // Which scene-graph level is a part (Open Inventor / VRML / glTF). See engine/io/README.md.
  enum class PartLevel { Auto, Shape, TopLevel, NamedNode };
  PartLevel partLevel = PartLevel::Auto;
  std::size_t maxTriangles = 50'000'000;  // refuse larger files with a clear message
  std::size_t maxParts = 200'000;
  std::size_t maxFileBytes = std::size_t{4} << 30;  // 4 GiB
  Tessellation tessellation;
  // Optional: progress(fraction, "tessellating 12 of 40 shapes") while loading and the cancel
  // check (a cancelled load throws Cancelled). The STEP / IGES reader reports and polls once per
  // phase and per shape tessellated; the other readers report the start and the end only.
  TaskContext* task = nullptr;
};

// True for the formats that are tessellated when read (STEP, IGES: by extension, as loadAssembly
// dispatches), the only ones LoadOptions::tessellation changes.
bool isTessellatedFormat(const std::string& path);

// Dispatches on the extension (.iv .wrl .obj .gltf .glb .stp .step .igs .iges), checking the content matches it.
Assembly loadAssembly(const std::string& path, const LoadOptions& options = {});

}  // namespace dismantle
