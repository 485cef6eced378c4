#include "engine/io/inventor_checks.h"

#include <Inventor/SbVec3f.h>
#include <Inventor/SbVec4f.h>
#include <Inventor/elements/SoCoordinateElement.h>
#include <Inventor/elements/SoLazyElement.h>
#include <Inventor/elements/SoMaterialBindingElement.h>
#include <Inventor/elements/SoNormalBindingElement.h>
#include <Inventor/elements/SoNormalElement.h>
#include <Inventor/elements/SoTextureCoordinateBindingElement.h>
#include <Inventor/elements/SoTextureCoordinateElement.h>
#include <Inventor/fields/SoMFFloat.h>
#include <Inventor/fields/SoMFInt32.h>
#include <Inventor/fields/SoMFVec3f.h>
#include <Inventor/fields/SoSFBool.h>
#include <Inventor/fields/SoSFEnum.h>
#include <Inventor/fields/SoSFInt32.h>
#include <Inventor/fields/SoSFNode.h>
#include <Inventor/misc/SoState.h>
#include <Inventor/nodes/SoFaceSet.h>
#include <Inventor/nodes/SoShape.h>
#include <Inventor/nodes/SoTriangleStripSet.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace dismantle {
namespace {

// Fields are looked up by name, so one check serves Inventor and VRML 2 shapes alike.
template <class F>
const F* fieldOf(const SoNode* node, const char* name) {
  if (!node) return nullptr;
  SoField* f = node->getField(SbName(name));
  return f && f->isOfType(F::getClassTypeId()) ? static_cast<const F*>(f) : nullptr;
}
const SoNode* nodeIn(const SoNode* node, const char* name) {
  const auto* f = fieldOf<SoSFNode>(node, name);
  return f ? f->getValue() : nullptr;
}
int countIn(const SoNode* node, const char* name) {
  const auto* f = fieldOf<SoMField>(node, name);
  return f ? f->getNum() : 0;
}
bool isDefaultIndex(const SoMFInt32& f) { return f.getNum() == 0 || (f.getNum() == 1 && f[0] == -1); }

// An element the action does not enable has no instance to ask (Coin would assert).
template <class E>
bool enabled(SoState* state) {
  return state->isElementEnabled(E::getClassStackIndex());
}
template <class E>
const E* elementOf(SoState* state) {
  return enabled<E>(state) ? E::getInstance(state) : nullptr;
}

// How a shape's normals, colours or texture coordinates are selected, as far as the checks care.
enum class Binding {
  Unindexed,         // overall, per part, per face or per vertex in order
  PerPartIndexed,    // through the attribute's own index: one per strip or face
  PerFaceIndexed,    // one per face (a strip set: per triangle)
  PerVertexIndexed,  // through its own index, else through coordIndex
  VrmlPerFace,       // VRML 2 colorPerVertex / normalPerVertex FALSE: own index optional
};

Binding fromElement(int value) {  // SoNormalBindingElement and SoMaterialBindingElement share values
  switch (value) {
    case SoNormalBindingElement::PER_PART_INDEXED: return Binding::PerPartIndexed;
    case SoNormalBindingElement::PER_FACE_INDEXED: return Binding::PerFaceIndexed;
    case SoNormalBindingElement::PER_VERTEX_INDEXED: return Binding::PerVertexIndexed;
    default: return Binding::Unindexed;
  }
}

// The arrays Coin will read for this shape: its own nodes (VRML 2 `coord`, `normal`, ...), an
// Inventor vertexProperty that supplies them, else what the traversal state holds.
struct Arrays {
  int coords = 0, normals = 0, colours = 0, texCoords = 0;
  const SbVec3f* coords3 = nullptr;
  const SbVec4f* coords4 = nullptr;
  Binding normalBinding = Binding::Unindexed, colourBinding = Binding::Unindexed, texBinding = Binding::Unindexed;
};

Arrays vrmlArrays(const SoShape* shape) {
  Arrays a;
  if (const auto* points = fieldOf<SoMFVec3f>(nodeIn(shape, "coord"), "point")) {
    a.coords = points->getNum();
    a.coords3 = points->getValues(0);
  }
  a.normals = countIn(nodeIn(shape, "normal"), "vector");
  a.colours = countIn(nodeIn(shape, "color"), "color");
  a.texCoords = countIn(nodeIn(shape, "texCoord"), "point");
  const auto perVertex = [&](const char* field) {
    const auto* f = fieldOf<SoSFBool>(shape, field);
    return f && f->getValue() ? Binding::PerVertexIndexed : Binding::VrmlPerFace;
  };
  a.normalBinding = perVertex("normalPerVertex");
  a.colourBinding = perVertex("colorPerVertex");
  a.texBinding = Binding::PerVertexIndexed;
  return a;
}

Arrays inventorArrays(SoState* state, const SoShape* shape) {
  Arrays a;
  const SoNode* vp = nodeIn(shape, "vertexProperty");
  if (const auto* v = fieldOf<SoMFVec3f>(vp, "vertex"); v && v->getNum() > 0) {
    a.coords = v->getNum();
    a.coords3 = v->getValues(0);
  } else if (const auto* c = elementOf<SoCoordinateElement>(state)) {
    a.coords = c->getNum();
    if (c->is3D()) a.coords3 = c->getArrayPtr3();
    else a.coords4 = c->getArrayPtr4();
  }
  // A vertexProperty's bindings hold when it supplies the attribute, the state's otherwise.
  const auto vpBinding = [&](const char* field) {
    const auto* f = fieldOf<SoSFEnum>(vp, field);
    return fromElement(f ? f->getValue() : SoNormalBindingElement::OVERALL);
  };
  if (int n = countIn(vp, "normal"); n > 0) {
    a.normals = n;
    a.normalBinding = vpBinding("normalBinding");
  } else if (const auto* e = elementOf<SoNormalElement>(state)) {
    a.normals = e->getNum();
    if (enabled<SoNormalBindingElement>(state)) a.normalBinding = fromElement(SoNormalBindingElement::get(state));
  }
  if (int n = countIn(vp, "orderedRGBA"); n > 0) {
    a.colours = n;
    a.colourBinding = vpBinding("materialBinding");
  } else if (const auto* e = elementOf<SoLazyElement>(state)) {
    a.colours = e->getNumDiffuse();
    if (enabled<SoMaterialBindingElement>(state)) a.colourBinding = fromElement(SoMaterialBindingElement::get(state));
  }
  if (int n = countIn(vp, "texCoord"); n > 0) {
    a.texCoords = n;
    a.texBinding = Binding::PerVertexIndexed;
  } else if (const auto* e = elementOf<SoTextureCoordinateElement>(state)) {
    a.texCoords = e->getNum();
    if (enabled<SoTextureCoordinateBindingElement>(state) &&
        SoTextureCoordinateBindingElement::get(state) == SoTextureCoordinateBindingElement::PER_VERTEX_INDEXED)
      a.texBinding = Binding::PerVertexIndexed;
  }
  return a;
}

// Every value is -1 (the end of a face or strip) or one of `count` items.
std::string badIndex(const SoMFInt32& index, std::int64_t count, const std::string& field, const char* items) {
  for (int i = 0; i < index.getNum(); ++i) {
    const std::int64_t v = index[i];
    if (v == -1) continue;
    if (v < -1) return field + "[" + std::to_string(i) + "] = " + std::to_string(v) + " is negative";
    if (v >= count)
      return field + "[" + std::to_string(i) + "] = " + std::to_string(v) + " is past its " + std::to_string(count) +
             " " + items;
  }
  return {};
}

// Faces (strips, polylines) of a coordIndex, and the triangles a strip set makes of them.
struct Runs {
  std::int64_t runs = 0, stripTriangles = 0;
};
Runs runsOf(const SoMFInt32& coordIndex) {
  Runs r;
  std::int64_t length = 0;
  for (int i = 0; i <= coordIndex.getNum(); ++i) {
    if (i == coordIndex.getNum() || coordIndex[i] < 0) {
      if (length > 0) ++r.runs;
      r.stripTriangles += std::max<std::int64_t>(length - 2, 0);
      length = 0;
    } else {
      ++length;
    }
  }
  return r;
}

// An attribute (normals, colours, texture coordinates) of an indexed shape is read through its
// own index field, or through coordIndex when that is left at its default and the binding is per
// vertex, indexed. Coin reads a per-face or per-part indexed binding's index array without
// looking: a missing one is a null dereference (SoIndexedFaceSet, SoIndexedTriangleStripSet), a
// short one reads past its end.
std::string badAttributeIndex(const SoShape* shape, const char* field, int count, Binding binding, const char* items) {
  const auto* coordIndex = fieldOf<SoMFInt32>(shape, "coordIndex");
  if (count <= 0 || !coordIndex || binding == Binding::Unindexed) return {};
  const auto* own = fieldOf<SoMFInt32>(shape, field);
  const bool given = own && !isDefaultIndex(*own);
  if (!given) {
    if (binding == Binding::PerVertexIndexed) {
      std::string why = badIndex(*coordIndex, count, "coordIndex", items);
      if (!why.empty()) return why + " (" + field + " is empty, so coordIndex selects them too)";
    }
    if (binding == Binding::PerPartIndexed || binding == Binding::PerFaceIndexed)
      return std::string("its ") + items + " are bound per " + (binding == Binding::PerPartIndexed ? "part" : "face") +
             ", indexed, but " + field + " is empty";
    return {};
  }
  if (std::string why = badIndex(*own, count, field, items); !why.empty()) return why;
  const Runs runs = runsOf(*coordIndex);
  const bool strips = shape->isOfType(SoType::fromName("IndexedTriangleStripSet"));
  const std::int64_t needed = binding == Binding::PerVertexIndexed ? coordIndex->getNum()
                              : binding == Binding::PerFaceIndexed && strips ? runs.stripTriangles
                                                                            : runs.runs;
  if (own->getNum() < needed)
    return std::string(field) + " has " + std::to_string(own->getNum()) + " entries where Coin reads " + std::to_string(needed);
  return {};
}

// Non-indexed shapes use consecutive coordinates from startIndex: FaceSet, TriangleStripSet and
// LineSet by numVertices, QuadMesh by rows × columns, PointSet by numPoints.
std::string badVertexCounts(const SoShape* shape, std::int64_t coords) {
  std::int64_t start = 0;
  if (const auto* s = fieldOf<SoSFInt32>(shape, "startIndex")) {
    start = s->getValue();
    if (start < 0) return "startIndex " + std::to_string(start) + " is negative";
  }
  std::int64_t needed = 0;
  if (const auto* counts = fieldOf<SoMFInt32>(shape, "numVertices")) {
    // Coin faults on a face of fewer than 3 vertices and loops without end on such a strip; -1
    // ("the rest") works only as the one entry.
    const bool triangles = shape->isOfType(SoFaceSet::getClassTypeId()) || shape->isOfType(SoTriangleStripSet::getClassTypeId());
    const std::int64_t least = triangles ? 3 : 0;
    if (counts->getNum() == 1 && (*counts)[0] == -1) {
      if (triangles && coords - start < least)
        return "numVertices -1 leaves " + std::to_string(std::max<std::int64_t>(coords - start, 0)) + " coordinates, fewer than 3";
    } else {
      for (int i = 0; i < counts->getNum(); ++i) {
        const std::int64_t n = (*counts)[i];
        if (n < 0) return "numVertices[" + std::to_string(i) + "] = " + std::to_string(n) + " is negative or not the only entry";
        if (n < least) return "numVertices[" + std::to_string(i) + "] = " + std::to_string(n) + " is fewer than 3 vertices";
        needed += n;
      }
    }
  } else if (const auto* points = fieldOf<SoSFInt32>(shape, "numPoints")) {
    if (points->getValue() < -1) return "numPoints " + std::to_string(points->getValue()) + " is negative";
    needed = std::max<std::int64_t>(points->getValue(), 0);
  }
  const auto* rows = fieldOf<SoSFInt32>(shape, "verticesPerColumn");
  const auto* columns = fieldOf<SoSFInt32>(shape, "verticesPerRow");
  if (rows && columns) {
    if (rows->getValue() < 0 || columns->getValue() < 0) return "verticesPerColumn or verticesPerRow is negative";
    needed = std::int64_t{rows->getValue()} * columns->getValue();
  }
  if (needed > 0 && start + needed > coords)
    return "uses coordinates " + std::to_string(start) + " to " + std::to_string(start + needed - 1) + " of its " +
           std::to_string(coords) + " coordinates";
  return {};
}

// VRML 2 ElevationGrid: xDimension × zDimension heights.
std::string badElevationGrid(const SoShape* shape) {
  const auto* x = fieldOf<SoSFInt32>(shape, "xDimension");
  const auto* z = fieldOf<SoSFInt32>(shape, "zDimension");
  const auto* height = fieldOf<SoMFFloat>(shape, "height");
  if (!x || !z || !height) return {};
  if (x->getValue() < 0 || z->getValue() < 0) return "xDimension or zDimension is negative";
  if (std::int64_t{x->getValue()} * z->getValue() > height->getNum())
    return std::to_string(x->getValue()) + " × " + std::to_string(z->getValue()) + " grid has " +
           std::to_string(height->getNum()) + " heights";
  for (int i = 0; i < height->getNum(); ++i)
    if (!std::isfinite((*height)[i])) return "height[" + std::to_string(i) + "] is not a finite number";
  return {};
}

std::string badCoordinates(const Arrays& a) {
  for (int i = 0; i < a.coords; ++i) {
    bool absurd = false;
    for (int k = 0; k < 3; ++k) absurd = absurd || absurdCoordinate(a.coords3 ? a.coords3[i][k] : a.coords4[i][k]);
    if (a.coords4) absurd = absurd || absurdCoordinate(a.coords4[i][3]) || a.coords4[i][3] == 0.0f;
    if (absurd) return "coordinate " + std::to_string(i) + " is not a finite point within ±1e12";
  }
  return {};
}

std::string firstProblem(SoState* state, const SoShape* shape) {
  const bool vrml2 = fieldOf<SoSFNode>(shape, "coord") != nullptr;
  const Arrays a = vrml2 ? vrmlArrays(shape) : inventorArrays(state, shape);
  if (a.coords > 0 && !a.coords3 && !a.coords4) return "its coordinates cannot be read";
  if (const auto* coordIndex = fieldOf<SoMFInt32>(shape, "coordIndex")) {
    if (std::string why = badIndex(*coordIndex, a.coords, "coordIndex", "coordinates"); !why.empty()) return why;
  } else if (std::string why = badVertexCounts(shape, a.coords); !why.empty()) {
    return why;
  }
  if (std::string why = badElevationGrid(shape); !why.empty()) return why;
  const char* normalIndex = "normalIndex";
  const char* colourIndex = vrml2 ? "colorIndex" : "materialIndex";
  const char* texIndex = vrml2 ? "texCoordIndex" : "textureCoordIndex";
  for (const std::string& why : {badAttributeIndex(shape, normalIndex, a.normals, a.normalBinding, "normals"),
                                 badAttributeIndex(shape, colourIndex, a.colours, a.colourBinding, "colours"),
                                 badAttributeIndex(shape, texIndex, a.texCoords, a.texBinding, "texture coordinates")})
    if (!why.empty()) return why;
  return badCoordinates(a);
}

}  // namespace

bool absurdCoordinate(float v) { return !(std::fabs(v) <= 1e12f); }

std::string unsafeShapeInput(SoState* state, const SoShape* shape) {
  const std::string why = firstProblem(state, shape);
  if (why.empty()) return why;
  const std::string name = shape->getName().getString();
  return std::string(shape->getTypeId().getName().getString()) + (name.empty() ? "" : " '" + name + "'") + ": " + why;
}

}  // namespace dismantle
