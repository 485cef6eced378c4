#pragma once
// Extended motions (§3.4.1.3): a user polyline of translations, the last continuing to infinity.
// Its blocking relations come from an exact sweep (engine/geometry/sweep.h) of the shrunk meshes
// of the moving parts against every other part's shrunk mesh, after culling by the bounding box of
// the whole swept path. Pure and thread-safe, so the UI can run it as a background task.
#include <vector>

#include "engine/assembly/assembly.h"
#include "engine/geometry/sweep.h"
#include "engine/preprocess/static_info.h"

namespace dismantle {

// Shrunk shapes of every part in world placement (the originals when the info has none).
class PartShapes {
 public:
  PartShapes(const Assembly& as, const StaticInfo& info);
  const SweepShape& shape(int part) const { return shapes_[part]; }
  int size() const { return static_cast<int>(shapes_.size()); }

 private:
  std::vector<SweepShape> shapes_;
};

// Parts not in `moving` that the path hits (ascending).
std::vector<int> extendedBlockers(const PartShapes& shapes, const std::vector<int>& moving,
                                  const std::vector<Vec3>& legs);

// Whether the box moved along the path (last leg to infinity) can meet `other`.
bool pathBoxMeets(const Aabb& box, const std::vector<Vec3>& legs, const Aabb& other);

}  // namespace dismantle
