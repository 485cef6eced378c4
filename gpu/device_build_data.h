#pragma once
// The device's view of a C-space build (cuda_cspace_build.h): the groups' representatives, one
// batch's obstacles and the output of the culling kernels, as plain data with device pointers.
#include <cstdint>

#include "engine/geometry/types.h"
#include "engine/preprocess/cspace/cspace_walk_impl.h"
#include "engine/preprocess/cspace/gauss_map.h"
#include "engine/preprocess/cspace/mesh_topology.h"
#include "engine/preprocess/cspace/query_region.h"

namespace dismantle::gpu {

using cspace::BvhNode;
using cspace::CapReach;
using cspace::CPrim;
using cspace::RegionGrid;
using cspace::TopoEdge;

constexpr int kBuildThreads = 128;  // threads per block of every build kernel
constexpr int kPerBlock = 8;        // faces or A edges per block of the culling kernels

// A GaussBuckets' lists (its flat arrays, device pointers), for the bucketed edge scan; valid = 0
// where the topology has none (edgeBuckets of a surface).
struct DevBuckets {
  const std::uint32_t* start = nullptr;      // per cell, kCells + 1
  const std::uint32_t* items = nullptr;
  const std::uint32_t* always = nullptr;
  const std::uint32_t* cellStart = nullptr;  // per item, count + 1
  const std::uint32_t* cells = nullptr;
  std::uint32_t alwaysCount = 0;
  int valid = 0;
};

// One group's representative in device memory.
struct DevTopo {
  const double* xyz = nullptr;
  const Tri* tris = nullptr;
  const double* faceNormal = nullptr;  // unit, 3 per triangle
  const std::uint32_t* nbrStart = nullptr;
  const std::uint32_t* nbr = nullptr;
  const CapReach* vertexReach = nullptr;         // cullable meshes only
  const CapReach* surfaceVertexReach = nullptr;  // every mesh
  const TopoEdge* edges = nullptr;
  const CapReach* edgeReach = nullptr;  // cullable meshes only
  const CapReach* surfaceEdgeReach = nullptr;
  DevBuckets edgeBuckets, surfaceEdgeBuckets;  // the edges' (solid, surface) Gauss-map lists
  std::uint32_t vertices = 0, triangles = 0, edgeCount = 0;
  int orientation = 1;
  int cullable = 0;
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};  // box of the vertices
  double absMax = 0;                            // max |coordinate|
};

// One obstacle of the batch: its groups, rules and region.
struct DevBuildJob {
  int ga = 0, gb = 0;
  int cull = 1, doCull = 0, surfaceCull = 0;
  int hasRegion = 0;
  RegionGrid region;  // device pointers when hasRegion
};

// A run of blocks over one job's faces of X (against Y's vertices) or A's edges (against B's).
struct Segment {
  int job = 0;
  int xIsB = 0;                // face–vertex: X = B (face(B) + vertex(−A)); else X = A
  std::uint32_t firstBlock = 0;
};

// Where the culling kernels append kept primitives.
struct Output {
  CPrim* prims;
  std::uint32_t* jobOf;
  unsigned long long* count;  // appended so far (may exceed capacity: the batch is rerun)
  std::uint32_t* jobCount;
  unsigned long long capacity;
};

}  // namespace dismantle::gpu
