#pragma once
// The planning view's renderer: background, opaque parts, ground, overlays, transparent parts, into an
// offscreen RenderTarget (windowed and headless alike); plus the ID-buffer pass for picking.
// A frame that would look like the last one is not drawn again: with a software rasteriser
// (llvmpipe) the 3D view is most of a frame's cost, and while preprocessing runs the UI redraws
// for its progress bars alone (issue 5). With the motion blur on and parts displaced, a frame is
// the blurred explosion preview (motion_blur.h): the parts that stay, the ground and the
// overlays are rasterised once, the displaced parts once per blur frame.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>

#include "engine/assembly/assembly.h"
#include "ui/gl/shader_program.h"
#include "ui/render/assembly_renderer.h"
#include "ui/render/camera.h"
#include "ui/render/ground_plane.h"
#include "ui/render/motion_blur.h"
#include "ui/render/overlay_renderer.h"
#include "ui/render/render_target.h"

namespace dismantle::ui {

struct ViewLook {
  Eigen::Vector3f backgroundTop{0.30f, 0.33f, 0.38f};
  Eigen::Vector3f backgroundBottom{0.11f, 0.12f, 0.14f};
  Eigen::Vector3f highlight{0.25f, 0.85f, 1.0f};  // selection
  int samples = 4;                                 // MSAA
};

class SceneRenderer {
 public:
  SceneRenderer();  // compiles the shaders; needs a current GL 4.5 context

  // The renderer keeps a reference: `assembly` must outlive it or the next setAssembly.
  void setAssembly(const Assembly* assembly);
  // Mutable access counts as a change: the next render() draws.
  AssemblyRenderer* parts() { return ++revision_, parts_.get(); }
  OverlayRenderer& overlay() { return ++revision_, overlay_; }
  ViewLook& look() { return look_; }  // compared by value (the Display panel holds it each frame)
  // The ground grid under the model (hidden by default; the workbench places and shows it).
  void setGround(const GroundPlane& ground) {
    if (!(ground == ground_)) ground_ = ground, ++revision_;
  }
  const GroundPlane& ground() const { return ground_; }
  // Static motion blur of the displaced parts (thesis §4.2.4.2); off (frames 0) by default. The
  // workbench turns it on for the explosion preview only.
  // The section plane (issue 21): parts keep what lies where dot((x, 1), plane) >= 0; the zero
  // vector shows everything. Overlays (arrows, guidelines) are never cut.
  void setSectionPlane(const Eigen::Vector4f& plane) {
    if (plane != section_) section_ = plane, ++revision_;
  }
  const Eigen::Vector4f& sectionPlane() const { return section_; }
  void setMotionBlur(const MotionBlurParams& blur) {
    if (!(blur == blur_)) blur_ = blur, ++revision_;
  }
  const MotionBlurParams& motionBlur() const { return blur_; }
  // On llvmpipe a blurred frame costs N + 1 passes (≈ 0.3 s at N = 16 in the workbench): with
  // this on, a frame whose camera moved since the last one is drawn sharp, and the first frame
  // with the camera at rest draws the blur, so orbiting stays fluid (the workbench sets it).
  void setBlurOnlyAtRest(bool on) { blurOnlyAtRest_ = on; }
  bool lastFrameBlurred() const { return lastBlurred_; }

  // Renders one frame of width×height pixels into target(), unless the camera, size, look and
  // content are those of the frame already there. Returns whether it drew.
  bool render(const OrbitCamera& camera, int width, int height);
  std::uint64_t drawnFrames() const { return drawn_; }
  std::size_t drawnTriangles() const { return parts_ ? parts_->drawnTriangles() : 0; }  // parts, per frame
  const RenderTarget& target() const { return target_; }
  // The part under pixel (x, y) of a width×height view, by the ID buffer.
  std::optional<int> pick(const OrbitCamera& camera, int width, int height, int x, int y);

  // Drawing added to a frame after the scene's passes, before the resolve, with the frame's depth
  // still bound (the animation view's cues: occlusion tests, rings, close-up insets). It runs only
  // when the frame is drawn, so whatever changes what it draws must call touch().
  using FrameExtra = std::function<void(SceneRenderer&, const OrbitCamera&, int width, int height)>;
  void setFrameExtra(FrameExtra extra) { extra_ = std::move(extra), ++revision_; }
  void touch() { ++revision_; }
  // The scene's passes (background, parts, ground, overlays) into the bound framebuffer and
  // viewport; `overlays` false leaves out the overlay primitives (phase snapshots).
  void drawPasses(const OrbitCamera& camera, float aspect, bool overlays = true);
  // Whether any sample of these parts passes the depth test against the frame drawn so far
  // (GL occlusion query; the parts' own depth is in it, so only other parts can hide them).
  // Call from a FrameExtra.
  bool anySamplePasses(const std::vector<int>& parts, const OrbitCamera& camera, float aspect);

 private:
  void setCommonUniforms(const ShaderProgram& program, const OrbitCamera& camera, float aspect) const;
  void clearWithBackground();
  void drawBackground();  // the gradient over the bound viewport; leaves the depth test on
  void drawTransparentParts();  // the see-through pass, with the part program bound
  // Issue 17: the x-ray parts (PartAppearance::xray) that other parts hide completely (an
  // occlusion query passes no sample, as the animation view's cues test it) are blended over
  // whatever hides them, once per pixel: a stencil pass marks where they are in front (depth
  // equal), then their fragments behind the depth buffer draw where nothing is marked. A part
  // partly in sight is left as it is, so the parts around it keep their colours. After the
  // see-through pass (which writes no depth): in the transparent style only opaque parts hide.
  // Needs the part program bound with the frame's uniforms (travel included).
  void drawXray();

  ShaderProgram partProgram_, overlayProgram_, idProgram_, backgroundProgram_;
  GlVertexArray emptyVao_;
  std::unique_ptr<AssemblyRenderer> parts_;
  OverlayRenderer overlay_;
  GroundRenderer groundRenderer_;
  GroundPlane ground_;
  RenderTarget target_;
  RenderTarget staying_;  // the blur's frame without the displaced parts (colour and depth)
  MotionBlur blurPass_;
  MotionBlurParams blur_;
  PickTarget pickTarget_;
  ViewLook look_;
  Eigen::Vector4f section_ = Eigen::Vector4f::Zero();
  FrameExtra extra_;
  GlQuery occlusionQuery_;
  // What the frame in target_ was drawn from.
  struct Drawn {
    Eigen::Matrix4f view = Eigen::Matrix4f::Zero(), projection = Eigen::Matrix4f::Zero();
    int width = 0, height = 0;
    ViewLook look;
    std::uint64_t revision = ~0ull;
    bool blurDeferred = false;  // drawn sharp while the camera moved: the next frame at rest blurs
  } last_;
  bool blurOnlyAtRest_ = false, lastBlurred_ = false;
  std::uint64_t revision_ = 0, drawn_ = 0;
};

}  // namespace dismantle::ui
