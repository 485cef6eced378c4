#pragma once
// What Coin3D trusts without checking (issue 15): a shape's generatePrimitives reads its
// coordinates (and normals, colours, texture coordinates) at whatever indices the file gives, so
// an index past the array reads foreign memory or faults (SoIndexedTriangleStripSet, an
// IndexedFaceSet index of 100000 over 4 points: a segmentation fault inside Coin; smaller ones
// silently make triangles out of garbage). These checks run on the traversal state just before
// Coin generates a shape's triangles, with the arrays Coin will use.
#include <string>

class SoState;
class SoShape;

namespace dismantle {

// Empty when Coin can triangulate `shape` under `state` safely; otherwise the problem in words,
// naming the shape ("IndexedTriangleStripSet 'strip': coordIndex[4] = 100000 is past its 4
// coordinates"). Checks coordinate indices and counts (indexed shapes, FaceSet / TriangleStripSet
// / LineSet vertex counts, QuadMesh rows × columns, start indices), normal / colour / texture
// indices that select from a supplied array, and that every coordinate is finite.
std::string unsafeShapeInput(SoState* state, const SoShape* shape);

// A coordinate no model has: NaN, infinite, or beyond ±1e12 model units (a binary file holds any
// float; squares and cross products of values near FLT_MAX overflow downstream).
bool absurdCoordinate(float v);

}  // namespace dismantle
