#include "ui/render/overlay_renderer.h"

#include <Eigen/Geometry>
#include <cmath>

#include "ui/render/shading_mesh.h"

namespace dismantle::ui {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr int kSegments = 24;

void vertex(std::vector<ShadingVertex>& out, const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
  out.push_back({{p.x(), p.y(), p.z()}, {n.x(), n.y(), n.z()}});
}

// Unit cylinder: radius 1 around +Z, z in [0, 1], with caps.
std::vector<ShadingVertex> unitCylinder() {
  std::vector<ShadingVertex> v;
  for (int i = 0; i < kSegments; ++i) {
    const float a0 = 2 * kPi * i / kSegments, a1 = 2 * kPi * (i + 1) / kSegments;
    const Eigen::Vector3f n0(std::cos(a0), std::sin(a0), 0), n1(std::cos(a1), std::sin(a1), 0);
    const Eigen::Vector3f z = Eigen::Vector3f::UnitZ();
    vertex(v, n0, n0), vertex(v, n1, n1), vertex(v, n1 + z, n1);
    vertex(v, n0, n0), vertex(v, n1 + z, n1), vertex(v, n0 + z, n0);
    vertex(v, Eigen::Vector3f::Zero(), -z), vertex(v, n1, -z), vertex(v, n0, -z);
    vertex(v, z, z), vertex(v, n0 + z, z), vertex(v, n1 + z, z);
  }
  return v;
}

// Unit cone: base radius 1 at z = 0, tip at z = 1.
std::vector<ShadingVertex> unitCone() {
  std::vector<ShadingVertex> v;
  const float slope = 1.0f / std::sqrt(2.0f);
  for (int i = 0; i < kSegments; ++i) {
    const float a0 = 2 * kPi * i / kSegments, a1 = 2 * kPi * (i + 1) / kSegments, am = 0.5f * (a0 + a1);
    const Eigen::Vector3f p0(std::cos(a0), std::sin(a0), 0), p1(std::cos(a1), std::sin(a1), 0);
    auto side = [&](float a) { return Eigen::Vector3f(std::cos(a) * slope, std::sin(a) * slope, slope); };
    vertex(v, p0, side(a0)), vertex(v, p1, side(a1)), vertex(v, Eigen::Vector3f::UnitZ(), side(am));
    vertex(v, Eigen::Vector3f::Zero(), -Eigen::Vector3f::UnitZ()), vertex(v, p1, -Eigen::Vector3f::UnitZ());
    vertex(v, p0, -Eigen::Vector3f::UnitZ());
  }
  return v;
}

std::vector<ShadingVertex> unitSphere() {
  std::vector<ShadingVertex> v;
  const int rings = 12;
  auto at = [&](int i, int j) {
    const float th = kPi * i / rings, ph = 2 * kPi * j / kSegments;
    return Eigen::Vector3f(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
  };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < kSegments; ++j) {
      const auto a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      vertex(v, a, a), vertex(v, b, b), vertex(v, c, c);
      vertex(v, a, a), vertex(v, c, c), vertex(v, d, d);
    }
  return v;
}

// Maps the unit primitive's +Z axis onto a→b with the given radius.
Eigen::Matrix4f along(const Eigen::Vector3f& a, const Eigen::Vector3f& b, float radius) {
  Eigen::Vector3f z = b - a;
  const float length = z.norm();
  z = length > 0 ? Eigen::Vector3f(z / length) : Eigen::Vector3f::UnitZ();
  const Eigen::Vector3f helper = std::abs(z.x()) < 0.9f ? Eigen::Vector3f::UnitX() : Eigen::Vector3f::UnitY();
  const Eigen::Vector3f x = z.cross(helper).normalized(), y = z.cross(x);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<3, 1>(0, 0) = x * radius;
  m.block<3, 1>(0, 1) = y * radius;
  m.block<3, 1>(0, 2) = z * std::max(length, 1e-9f);
  m.block<3, 1>(0, 3) = a;
  return m;
}

void setupKind(GlBuffer& vertices, GlVertexArray& vao, GLsizei& count, const std::vector<ShadingVertex>& mesh) {
  vertices = GlBuffer::create();
  glNamedBufferStorage(vertices.id(), GLsizeiptr(mesh.size() * sizeof(ShadingVertex)), mesh.data(), 0);
  count = GLsizei(mesh.size());
  vao = GlVertexArray::create();
  glVertexArrayVertexBuffer(vao.id(), 0, vertices.id(), 0, sizeof(ShadingVertex));
  for (GLuint loc : {0u, 1u}) {
    glEnableVertexArrayAttrib(vao.id(), loc);
    glVertexArrayAttribBinding(vao.id(), loc, 0);
  }
  glVertexArrayAttribFormat(vao.id(), 0, 3, GL_FLOAT, GL_FALSE, offsetof(ShadingVertex, position));
  glVertexArrayAttribFormat(vao.id(), 1, 3, GL_FLOAT, GL_FALSE, offsetof(ShadingVertex, normal));
  glVertexArrayBindingDivisor(vao.id(), 1, 1);
  for (GLuint c = 0; c < 5; ++c) {  // model columns 2..5, colour 6
    glEnableVertexArrayAttrib(vao.id(), 2 + c);
    glVertexArrayAttribBinding(vao.id(), 2 + c, 1);
    glVertexArrayAttribFormat(vao.id(), 2 + c, 4, GL_FLOAT, GL_FALSE, c * 16);
  }
}

}  // namespace

OverlayRenderer::OverlayRenderer() {
  setupKind(cylinder_.vertices, cylinder_.vao, cylinder_.vertexCount, unitCylinder());
  setupKind(cone_.vertices, cone_.vao, cone_.vertexCount, unitCone());
  setupKind(sphere_.vertices, sphere_.vao, sphere_.vertexCount, unitSphere());
}

void OverlayRenderer::clear() {
  for (Kind* k : {&cylinder_, &cone_, &sphere_}) {
    k->pending.clear();
    k->dirty = true;
  }
}

bool OverlayRenderer::empty() const {
  return cylinder_.pending.empty() && cone_.pending.empty() && sphere_.pending.empty();
}

OverlayRenderer::Counts OverlayRenderer::counts() const {
  return {cylinder_.pending.size() / 20, cone_.pending.size() / 20, sphere_.pending.size() / 20};
}

void OverlayRenderer::add(Kind& kind, const Eigen::Matrix4f& model, const Eigen::Vector4f& colour) {
  kind.pending.insert(kind.pending.end(), model.data(), model.data() + 16);
  kind.pending.insert(kind.pending.end(), colour.data(), colour.data() + 4);
  kind.dirty = true;
}

void OverlayRenderer::addTube(const Eigen::Vector3f& a, const Eigen::Vector3f& b, float radius,
                              const Eigen::Vector4f& colour) {
  add(cylinder_, along(a, b, radius), colour);
}
void OverlayRenderer::addCone(const Eigen::Vector3f& base, const Eigen::Vector3f& tip, float radius,
                              const Eigen::Vector4f& colour) {
  add(cone_, along(base, tip, radius), colour);
}
void OverlayRenderer::addSphere(const Eigen::Vector3f& centre, float radius, const Eigen::Vector4f& colour) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<3, 3>(0, 0) *= radius;
  m.block<3, 1>(0, 3) = centre;
  add(sphere_, m, colour);
}
void OverlayRenderer::addArrow(const Eigen::Vector3f& from, const Eigen::Vector3f& to, float radius,
                               const Eigen::Vector4f& colour) {
  const float length = (to - from).norm();
  if (length <= 0) return;
  const float head = std::min(length / 3.0f, radius * 7.0f);
  const Eigen::Vector3f dir = (to - from) / length, neck = to - dir * head;
  addTube(from, neck, radius, colour);
  addCone(neck, to, radius * 2.6f, colour);
}

void OverlayRenderer::upload(Kind& kind) {
  if (!kind.dirty) return;
  kind.dirty = false;
  const std::size_t count = kind.pending.size() / 20;
  if (count == 0) return;
  if (count > kind.capacity) {
    kind.capacity = std::max<std::size_t>(count * 2, 64);
    kind.instances = GlBuffer::create();
    glNamedBufferStorage(kind.instances.id(), GLsizeiptr(kind.capacity * 80), nullptr, GL_DYNAMIC_STORAGE_BIT);
    glVertexArrayVertexBuffer(kind.vao.id(), 1, kind.instances.id(), 0, 80);
  }
  glNamedBufferSubData(kind.instances.id(), 0, GLsizeiptr(kind.pending.size() * sizeof(float)), kind.pending.data());
}

void OverlayRenderer::draw() {
  for (Kind* k : {&cylinder_, &cone_, &sphere_}) {
    upload(*k);
    const std::size_t count = k->pending.size() / 20;
    if (count == 0) continue;
    glBindVertexArray(k->vao.id());
    glDrawArraysInstanced(GL_TRIANGLES, 0, k->vertexCount, GLsizei(count));
  }
}

}  // namespace dismantle::ui
