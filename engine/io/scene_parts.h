#pragma once
// Turning the shapes of a scene graph (Open Inventor, VRML, glTF) into parts: which node level is
// a part (LoadOptions::PartLevel, engine/io/README.md) and in which frame its mesh is kept.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "engine/assembly/assembly.h"

namespace dismantle {

// One node on the path from the scene root down to a shape.
struct SceneStep {
  int child = 0;        // index among its parent's children (distinguishes instances of a node)
  std::string name;     // empty when the node has no (meaningful) name
  bool isShape = false; // the shape / mesh node at the end of a path
};

// One traversal occurrence of a shape: the same node reached along two paths is two occurrences.
struct ShapeOccurrence {
  std::vector<SceneStep> path;              // root's child .. shape node (inclusive)
  Eigen::Matrix4d model = Eigen::Matrix4d::Identity();  // shape-local -> world, column vectors
  std::shared_ptr<const Mesh> mesh;         // in the shape's local frame
  std::string fallbackName;                 // used when no node on the part's path has a name
  double precision = 0;                     // relative precision of the stored coordinates (RawPart)
};

enum class PartRule {
  EachShape,          // every occurrence is a part
  TopLevel,           // every child of the deepest node common to all shapes
  NearestNamedGroup,  // nearest named group above the shape, below the common node; else TopLevel
  NearestNamedNode,   // as above, but the shape itself counts when named
};

// Groups occurrences into parts in traversal order. A part's frame (R, t) is its first
// occurrence's model matrix, so repeated instances placed by equal rotations get equal local
// meshes and land in one part group; other occurrences of the part are expressed in that frame.
std::vector<RawPart> partsFromOccurrences(const std::vector<ShapeOccurrence>& occurrences, PartRule rule);

}  // namespace dismantle
