#include "ui/render/assembly_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "ui/render/shading_mesh.h"

namespace dismantle::ui {
namespace {

struct Instance {
  float offset[3];
  std::uint8_t colour[4];
  std::uint32_t id;
  std::uint32_t flags;
  float displacement[3];  // scaled by the shader's uTravel (motion blur frames)
};
static_assert(sizeof(Instance) == 36);

constexpr std::uint32_t kSelected = 1, kProblem = 2, kContext = 8;  // 4 is the overlay's (part_fs.glsl)

std::uint8_t toByte(float v) { return std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

}  // namespace

AssemblyRenderer::AssemblyRenderer(const Assembly& assembly) : assembly_(assembly) {
  instances_ = GlBuffer::create();
  glNamedBufferStorage(instances_.id(), GLsizeiptr(std::max<std::size_t>(assembly.parts.size(), 1) * sizeof(Instance)),
                       nullptr, GL_DYNAMIC_STORAGE_BIT);
  groups_.resize(assembly.groups.size());
  for (std::size_t g = 0; g < assembly.groups.size(); ++g) {
    GroupDraw& d = groups_[g];
    const std::vector<ShadingVertex> verts = buildShadingVertices(assembly.groups[g].shape);
    d.vertexCount = GLsizei(verts.size());
    triangles_ += assembly.groups[g].shape.triangleCount() * assembly.groups[g].members.size();
    d.vertices = GlBuffer::create();
    glNamedBufferStorage(d.vertices.id(), GLsizeiptr(std::max<std::size_t>(verts.size(), 1) * sizeof(ShadingVertex)),
                         verts.empty() ? nullptr : verts.data(), 0);
    d.vao = GlVertexArray::create();
    const GLuint vao = d.vao.id();
    glVertexArrayVertexBuffer(vao, 0, d.vertices.id(), 0, sizeof(ShadingVertex));
    glVertexArrayVertexBuffer(vao, 1, instances_.id(), 0, sizeof(Instance));
    glVertexArrayBindingDivisor(vao, 1, 1);
    auto attrib = [&](GLuint loc, GLuint binding) {
      glEnableVertexArrayAttrib(vao, loc);
      glVertexArrayAttribBinding(vao, loc, binding);
    };
    attrib(0, 0);
    glVertexArrayAttribFormat(vao, 0, 3, GL_FLOAT, GL_FALSE, offsetof(ShadingVertex, position));
    attrib(1, 0);
    glVertexArrayAttribFormat(vao, 1, 3, GL_FLOAT, GL_FALSE, offsetof(ShadingVertex, normal));
    attrib(2, 1);
    glVertexArrayAttribFormat(vao, 2, 3, GL_FLOAT, GL_FALSE, offsetof(Instance, offset));
    attrib(3, 1);
    glVertexArrayAttribFormat(vao, 3, 4, GL_UNSIGNED_BYTE, GL_TRUE, offsetof(Instance, colour));
    attrib(4, 1);
    glVertexArrayAttribIFormat(vao, 4, 1, GL_UNSIGNED_INT, offsetof(Instance, id));
    attrib(5, 1);
    glVertexArrayAttribIFormat(vao, 5, 1, GL_UNSIGNED_INT, offsetof(Instance, flags));
    attrib(6, 1);
    glVertexArrayAttribFormat(vao, 6, 3, GL_FLOAT, GL_FALSE, offsetof(Instance, displacement));
  }
  setAppearance(std::vector<PartAppearance>(assembly.parts.size()));
}

void AssemblyRenderer::setAppearance(const std::vector<PartAppearance>& parts) {
  std::vector<Instance> data;
  data.reserve(assembly_.parts.size());
  transparentCount_ = 0;
  moving_ = false;
  drawnTriangles_ = 0;
  slotOf_.assign(assembly_.parts.size(), InstanceSlot{});
  xray_.clear();
  for (std::size_t p = 0; p < parts.size() && p < assembly_.parts.size(); ++p)
    if (parts[p].visible && parts[p].xray) xray_.push_back(int(p));
  auto push = [&](int p) {
    slotOf_[std::size_t(p)] = {assembly_.parts[std::size_t(p)].group, GLuint(data.size())};
    const PartAppearance& a = parts[std::size_t(p)];
    const Vec3& o = assembly_.parts[std::size_t(p)].offset;
    Instance in{};
    for (int c = 0; c < 3; ++c) in.offset[c] = float(o[c]), in.displacement[c] = a.displacement[c];
    for (int c = 0; c < 4; ++c) in.colour[c] = toByte(a.colour[c]);
    in.id = std::uint32_t(p + 1);
    in.flags = (a.selected ? kSelected : 0) | (a.problem ? kProblem : 0) | (a.pickable ? 0 : kContext);
    moving_ = moving_ || a.displacement != Eigen::Vector3f::Zero();
    data.push_back(in);
  };
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    GroupDraw& d = groups_[g];
    const auto& members = assembly_.groups[g].members;
    // Opaque parts that stay, then opaque parts that move: one contiguous range for drawOpaque,
    // two for the motion blur, which rasterises the parts that stay only once.
    auto opaque = [&](int p) { return parts[std::size_t(p)].visible && parts[std::size_t(p)].colour.w() >= 0.999f; };
    auto moves = [&](int p) { return parts[std::size_t(p)].displacement != Eigen::Vector3f::Zero(); };
    d.opaqueFirst = GLuint(data.size());
    for (int p : members)
      if (opaque(p) && !moves(p)) push(p);
    d.movingFirst = GLuint(data.size());
    for (int p : members)
      if (opaque(p) && moves(p)) push(p);
    d.opaqueCount = GLuint(data.size()) - d.opaqueFirst;
    d.transparentFirst = GLuint(data.size());
    for (int p : members)
      if (parts[std::size_t(p)].visible && parts[std::size_t(p)].colour.w() < 0.999f) push(p);
    d.transparentCount = GLuint(data.size()) - d.transparentFirst;
    transparentCount_ += d.transparentCount;
    drawnTriangles_ += std::size_t(d.opaqueCount + d.transparentCount) * std::size_t(d.vertexCount / 3);
  }
  if (!data.empty())
    glNamedBufferSubData(instances_.id(), 0, GLsizeiptr(data.size() * sizeof(Instance)), data.data());
}

void AssemblyRenderer::drawOpaque() const {
  for (const GroupDraw& d : groups_) {
    if (d.opaqueCount == 0 || d.vertexCount == 0) continue;
    glBindVertexArray(d.vao.id());
    glDrawArraysInstancedBaseInstance(GL_TRIANGLES, 0, d.vertexCount, GLsizei(d.opaqueCount), d.opaqueFirst);
  }
}

void AssemblyRenderer::drawOpaqueStaying() const {
  for (const GroupDraw& d : groups_) {
    if (d.movingFirst == d.opaqueFirst || d.vertexCount == 0) continue;
    glBindVertexArray(d.vao.id());
    glDrawArraysInstancedBaseInstance(GL_TRIANGLES, 0, d.vertexCount, GLsizei(d.movingFirst - d.opaqueFirst),
                                      d.opaqueFirst);
  }
}

void AssemblyRenderer::drawOpaqueMoving() const {
  for (const GroupDraw& d : groups_) {
    const GLuint count = d.opaqueFirst + d.opaqueCount - d.movingFirst;
    if (count == 0 || d.vertexCount == 0) continue;
    glBindVertexArray(d.vao.id());
    glDrawArraysInstancedBaseInstance(GL_TRIANGLES, 0, d.vertexCount, GLsizei(count), d.movingFirst);
  }
}

void AssemblyRenderer::drawTransparent() const {
  for (const GroupDraw& d : groups_) {
    if (d.transparentCount == 0 || d.vertexCount == 0) continue;
    glBindVertexArray(d.vao.id());
    glDrawArraysInstancedBaseInstance(GL_TRIANGLES, 0, d.vertexCount, GLsizei(d.transparentCount),
                                      d.transparentFirst);
  }
}

void AssemblyRenderer::drawParts(const std::vector<int>& parts) const {
  for (int p : parts) {
    if (p < 0 || std::size_t(p) >= slotOf_.size() || slotOf_[std::size_t(p)].group < 0) continue;
    const InstanceSlot& s = slotOf_[std::size_t(p)];
    const GroupDraw& d = groups_[std::size_t(s.group)];
    if (d.vertexCount == 0) continue;
    glBindVertexArray(d.vao.id());
    glDrawArraysInstancedBaseInstance(GL_TRIANGLES, 0, d.vertexCount, 1, s.index);
  }
}

void AssemblyRenderer::drawAll() const {
  drawOpaque();
  drawTransparent();
}

}  // namespace dismantle::ui
