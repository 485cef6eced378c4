#pragma once
// Static motion blur for the explosion preview (thesis §4.2.4.2). The thesis draws frames
// i = 0..N with each moved partition at L_i = i/N·L_F + (1 − i/N)·L_I and folds them into the
// accumulation buffer: acc = acc·PERSISTENCE + frame·(1 − PERSISTENCE). Core GL 4.5 has no
// accumulation buffer, so a float (RGBA16F) target holds it and a full-screen pass with a
// constant blend factor does the folding.
//
// One change to the thesis: it returns the accumulation with weight 1, so every pixel, moved or
// not, ends darkened by PERSISTENCE^(N+1) (17% of its brightness left at N = 16, P = 0.9). We keep
// the accumulation normalised (divided by the weights so far), which is the thesis's image scaled
// by 1/(1 − P^(N+1)): a pixel that is the same in every frame keeps exactly its colour, and P = 1
// is the plain average of the frames.
#include <functional>
#include <vector>

#include "ui/gl/gl_object.h"
#include "ui/gl/shader_program.h"
#include "ui/render/motion_blur_params.h"
#include "ui/render/render_target.h"

namespace dismantle::ui {

// Weight of frame i = 0..N in the final image: (1 − P)·P^(N−i) / (1 − P^(N+1)) (1/(N+1) for
// P = 1); they sum to 1 and grow towards the final frame.
std::vector<double> motionBlurWeights(const MotionBlurParams& params);

class MotionBlur {
 public:
  MotionBlur();  // compiles its shader; needs a current GL 4.5 context

  // For i = 0..N, drawFrame(i/N) renders frame i into `view` (resolved into its texture); the
  // frame is folded into the accumulation. At the end the accumulation is copied into view's
  // texture, which then holds the blurred image.
  void render(const MotionBlurParams& params, RenderTarget& view, const std::function<void(float travel)>& drawFrame);

 private:
  void resize(int width, int height);
  ShaderProgram program_;
  GlVertexArray vao_;
  GlTexture accumulation_;
  GlFramebuffer fbo_;
  int width_ = 0, height_ = 0;
};

}  // namespace dismantle::ui
