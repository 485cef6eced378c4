#include "engine/io/scene_parts.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <map>

namespace dismantle {
namespace {

// Length of the path prefix shared by every occurrence (the "common node" is at depth-1).
std::size_t commonDepth(const std::vector<ShapeOccurrence>& occ) {
  if (occ.empty()) return 0;
  std::size_t depth = occ[0].path.size();
  for (const ShapeOccurrence& o : occ) {
    std::size_t d = 0;
    while (d < depth && d < o.path.size() && o.path[d].child == occ[0].path[d].child) ++d;
    depth = d;
  }
  return depth;
}

// How many leading steps of the path identify the part this occurrence belongs to.
std::size_t partDepth(const ShapeOccurrence& o, std::size_t common, PartRule rule) {
  const std::size_t n = o.path.size();
  const std::size_t topLevel = std::min(common + 1, n);
  switch (rule) {
    case PartRule::EachShape:
      return n;
    case PartRule::TopLevel:
      return topLevel;
    case PartRule::NearestNamedGroup:
    case PartRule::NearestNamedNode: {
      const std::size_t last = rule == PartRule::NearestNamedNode ? n : n - 1;  // exclusive end
      for (std::size_t k = last; k-- > common;)
        if (!o.path[k].name.empty()) return k + 1;
      return topLevel;
    }
  }
  return n;
}

// Ids for the scene nodes on the paths: a node is its parent's id and its child index, so the
// same node reached along two paths (an instance used twice) is two nodes, as it is two places.
class NodeIds {
 public:
  // The named nodes of path[from, to), outermost first, each with its id.
  std::vector<RawAssemblyNode> chain(const std::vector<SceneStep>& path, std::size_t from, std::size_t to) {
    std::vector<RawAssemblyNode> out;
    std::uint64_t id = 0;  // the scene root
    for (std::size_t k = 0; k < to; ++k) {
      id = ids_.try_emplace({id, path[k].child}, ids_.size() + 1).first->second;
      if (k >= from && !path[k].name.empty()) out.push_back({id, path[k].name});
    }
    return out;
  }

 private:
  std::map<std::pair<std::uint64_t, int>, std::uint64_t> ids_;
};

Eigen::Matrix3d linearPart(const Eigen::Matrix4d& m) { return m.topLeftCorner<3, 3>(); }

constexpr double kComposedPrecision = 1e-6;

}  // namespace

std::vector<RawPart> partsFromOccurrences(const std::vector<ShapeOccurrence>& occurrences, PartRule rule) {
  const std::size_t common = commonDepth(occurrences);
  struct Building {
    RawPart part;
    Eigen::Matrix4d frame;
    Eigen::Matrix4d toLocal;  // frame^-1
    bool frameInvertible = true;
    std::size_t occurrences = 0;
    std::string firstShapeName, firstFallback;
    bool partNodeNamed = false;
  };
  std::vector<Building> parts;
  std::map<std::vector<int>, std::size_t> partOfKey;
  NodeIds nodeIds;

  for (const ShapeOccurrence& o : occurrences) {
    if (o.path.empty() || !o.mesh) continue;
    const std::size_t depth = partDepth(o, common, rule);
    std::vector<int> key(depth);
    for (std::size_t k = 0; k < depth; ++k) key[k] = o.path[k].child;
    auto [it, inserted] = partOfKey.try_emplace(std::move(key), parts.size());
    if (inserted) {
      Building b;
      b.frame = o.model;
      const Eigen::Matrix3d R = linearPart(o.model);
      // A singular placement (zero scale) cannot be a frame: keep such a part in world coordinates.
      const double scale = std::max(R.cwiseAbs().maxCoeff(), 1e-300);
      b.frameInvertible = R.allFinite() && std::abs(R.determinant()) > 1e-12 * scale * scale * scale;
      if (b.frameInvertible) {
        b.toLocal = o.model.inverse();
        b.part.R = R;
        b.part.t = o.model.topRightCorner<3, 1>();
      } else {
        b.frame = b.toLocal = Eigen::Matrix4d::Identity();
      }
      b.part.name = o.path[depth - 1].name;
      // The nodes between the common node and the part's own node: the file's subassemblies.
      b.part.enclosing = nodeIds.chain(o.path, common, depth - 1);
      b.partNodeNamed = !b.part.name.empty();
      b.firstShapeName = o.path.back().name;
      b.firstFallback = o.fallbackName;
      parts.push_back(std::move(b));
    }
    Building& b = parts[it->second];
    ++b.occurrences;
    b.part.precision = std::max(b.part.precision, o.precision);
    if (b.frameInvertible && o.model == b.frame) {
      b.part.mesh.append(*o.mesh);  // the common case: exact, no arithmetic
    } else {
      // Re-expressed through (float-derived) matrices: trust fewer digits.
      b.part.precision = std::max(b.part.precision, kComposedPrecision);
      const Eigen::Matrix4d m = b.toLocal * o.model;
      b.part.mesh.append(o.mesh->transformed(linearPart(m), m.topRightCorner<3, 1>()));
    }
  }

  std::vector<RawPart> out;
  out.reserve(parts.size());
  for (Building& b : parts) {
    if (!b.partNodeNamed) {
      // An unnamed part node: a single shape may still carry a name, or the format a fallback.
      b.part.name = b.occurrences == 1 && !b.firstShapeName.empty() ? b.firstShapeName : b.firstFallback;
    }
    out.push_back(std::move(b.part));
  }
  return out;
}

}  // namespace dismantle
