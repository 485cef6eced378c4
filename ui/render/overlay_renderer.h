#pragma once
// 3D overlays drawn with the parts: removal-action arrows (§3.4.1.2: one for singular, two for
// dual with the first as long as the chosen stop), contact-graph tubes and nodes, explosion
// guidelines. Unit cylinder / cone / sphere meshes, instanced with a model matrix each.
#include <Eigen/Core>
#include <vector>

#include "ui/gl/gl_object.h"

namespace dismantle::ui {

class OverlayRenderer {
 public:
  OverlayRenderer();  // needs a current GL context

  void clear();
  void addTube(const Eigen::Vector3f& a, const Eigen::Vector3f& b, float radius, const Eigen::Vector4f& colour);
  void addCone(const Eigen::Vector3f& base, const Eigen::Vector3f& tip, float radius, const Eigen::Vector4f& colour);
  void addSphere(const Eigen::Vector3f& centre, float radius, const Eigen::Vector4f& colour);
  // Shaft + head from `from` to `to`; the head is at most a third of the length.
  void addArrow(const Eigen::Vector3f& from, const Eigen::Vector3f& to, float radius, const Eigen::Vector4f& colour);
  bool empty() const;
  // What has been added since clear(), by primitive (tests check what an overlay holds).
  struct Counts {
    std::size_t tubes = 0, cones = 0, spheres = 0;
  };
  Counts counts() const;

  // Uploads what was added since the last upload, then draws (caller binds the program).
  void draw();

 private:
  struct Kind {
    GlBuffer vertices;
    GlBuffer instances;
    GlVertexArray vao;
    GLsizei vertexCount = 0;
    std::size_t capacity = 0;
    std::vector<float> pending;  // 20 floats per instance: model (column-major) + colour
    bool dirty = true;
  };
  void add(Kind& kind, const Eigen::Matrix4f& model, const Eigen::Vector4f& colour);
  void upload(Kind& kind);
  Kind cylinder_, cone_, sphere_;
};

}  // namespace dismantle::ui
