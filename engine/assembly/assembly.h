#pragma once
// The assembly model (SPEC §2, thesis §3.3.3): parts, part groups and their meshes.
//
//   meshes[m]          a distinct base-component mesh in its local frame (centred at its centroid)
//   groups[g].shape    meshes[groups[g].mesh] rotated/scaled by groups[g].R: the group's
//                      representative, in world orientation, in the group frame
//   parts[p]           world geometry = groups[parts[p].group].shape translated by parts[p].offset
//
// Members of a group differ only by translation, so every translation-invariant computation
// (C-Space obstacles, shrinking) is done once per group.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/geometry/mesh.h"

namespace dismantle {

struct Part {
  int index = 0;          // stable, in file order
  std::string name;       // unique: duplicates get "#k" (k = 2, 3, ...)
  int group = 0;
  Vec3 offset = Vec3::Zero();  // translation of the group frame to this part's place
  Mat3 fileRotation = Mat3::Identity();    // placement as the file gave it (R, t)
  Vec3 fileTranslation = Vec3::Zero();
  bool fixed = false;
  bool separator = false;  // a separator is also fixed (§3.3.1)
};

struct PartGroup {
  int index = 0;
  int mesh = 0;                  // index into Assembly::meshes
  Mat3 R = Mat3::Identity();     // rotation/scale shared by all members
  std::vector<int> members;      // part indices, ascending
  Mesh shape;                    // meshes[mesh] transformed by R
  Aabb box;                      // shape's bounding box (group frame)
  // Principal axes (columns, orthonormal): the file's rotation when it placed the parts with one,
  // otherwise the principal component axes of the surface (SPEC §3.4).
  Mat3 principalAxes = Mat3::Identity();
  bool axesFromFile = false;
};

// A subassembly of the file's product structure (issue 21): a named glTF node, Inventor group or
// STEP assembly instance with at least two parts below it. They form a tree below the whole
// assembly; the planner starts from it (the initial partitioning, §4.2.1, with the file's names).
struct Subassembly {
  std::string name;           // unique among subassemblies (duplicates get "#k", as parts do)
  int parent = -1;            // index into Assembly::subassemblies (always smaller); −1: the whole assembly
  std::vector<int> parts;     // parts directly in it (not in a child subassembly), ascending
  std::vector<int> children;  // subassemblies directly in it, ascending
};

struct Assembly {
  std::string file;    // where it came from (for messages)
  std::string format;  // "iv", "wrl", "obj", "gltf", "glb", "memory"
  std::vector<Mesh> meshes;
  std::vector<PartGroup> groups;
  std::vector<Part> parts;
  std::vector<std::string> warnings;
  // Parents before children; every one has at least two members (parts or children) and fewer
  // parts than the assembly. Empty for formats without structure (OBJ, placed OBJ).
  std::vector<Subassembly> subassemblies;
  Aabb bbox;             // BB0
  double diameter = 0;   // L = BB0's diagonal

  std::size_t triangleCount() const;
  Mesh worldMesh(int part) const;          // the part's triangles in world coordinates
  Aabb partBox(int part) const;
  std::optional<int> findPart(const std::string& name) const;
  const Mesh& shapeOf(int part) const { return groups[parts[part].group].shape; }
};

// One node of the file's structure above a part, as a loader sees it: `id` tells nodes apart
// (the same name may occur in several places), `name` is the file's name for it.
struct RawAssemblyNode {
  std::uint64_t id = 0;
  std::string name;
  bool operator==(const RawAssemblyNode&) const = default;
};

// One part as a loader sees it: a mesh in some local frame and its placement world = R*v + t.
struct RawPart {
  std::string name;
  Mesh mesh;
  Mat3 R = Mat3::Identity();
  Vec3 t = Vec3::Zero();
  // Relative precision the file stored the mesh's coordinates with (each off by at most
  // precision·|coordinate|): 2^-24 for floats, 5e-6 for 6 significant digits, 0 when exact.
  // Mesh identity (part groups) tolerates that much, so baked copies still group.
  double precision = 0;
  // The named nodes that enclose the part, outermost first, below the node common to every part
  // and above the part's own node (subassemblies.h makes the tree of them).
  std::vector<RawAssemblyNode> enclosing;
};

// Builds the assembly: unique names, part groups from geometry identity and equal R (within
// 1e-6), distinct meshes, principal axes, BB0. Throws InputError(file, ...) when a mesh is
// invalid (non-finite coordinates, indices out of range); degenerate triangles are dropped with a
// warning; parts without triangles are dropped with a warning. Throws if no part is left.
Assembly buildAssembly(std::vector<RawPart> raw, const std::string& file, const std::string& format);

}  // namespace dismantle
