#pragma once
// Instanced drawing of an assembly (SPEC §5): one vertex buffer per part group shape, one
// instance per part (offset, colour, pick id, flags). Opaque and transparent members of each
// group are kept in separate instance ranges so each pass is one draw call per group.
#include <vector>

#include "engine/assembly/assembly.h"
#include "ui/gl/gl_object.h"
#include "ui/render/part_appearance.h"

namespace dismantle::ui {

class AssemblyRenderer {
 public:
  // Uploads every group's shape; needs a current GL context.
  explicit AssemblyRenderer(const Assembly& assembly);

  void setAppearance(const std::vector<PartAppearance>& parts);
  // Draw calls only; the caller binds the program and sets state.
  void drawOpaque() const;
  // The two halves of drawOpaque: parts without a displacement, parts with one.
  void drawOpaqueStaying() const;
  void drawOpaqueMoving() const;
  void drawTransparent() const;
  void drawAll() const;  // for the ID buffer
  // These parts only, as last given (hidden ones are skipped): one draw call per part.
  void drawParts(const std::vector<int>& parts) const;
  bool hasTransparent() const { return transparentCount_ > 0; }
  // The visible parts given with `xray` (ascending), for SceneRenderer's x-ray pass.
  const std::vector<int>& xrayParts() const { return xray_; }
  bool hasMoving() const { return moving_; }  // a visible part has a displacement
  std::size_t triangleCount() const { return triangles_; }
  // What drawAll() draws with the current appearance (hidden parts are not drawn).
  std::size_t drawnTriangles() const { return drawnTriangles_; }

 private:
  struct GroupDraw {
    GlBuffer vertices;
    GlVertexArray vao;
    GLsizei vertexCount = 0;
    GLuint opaqueFirst = 0, opaqueCount = 0;  // staying parts first, moving from movingFirst on
    GLuint movingFirst = 0;
    GLuint transparentFirst = 0, transparentCount = 0;
  };
  const Assembly& assembly_;
  std::vector<GroupDraw> groups_;
  GlBuffer instances_;
  struct InstanceSlot {
    int group = -1;  // −1: hidden
    GLuint index = 0;
  };
  std::vector<InstanceSlot> slotOf_;  // per part, where setAppearance put its instance
  std::size_t transparentCount_ = 0;
  std::vector<int> xray_;
  bool moving_ = false;
  std::size_t triangles_ = 0;
  std::size_t drawnTriangles_ = 0;
};

}  // namespace dismantle::ui
