#pragma once
// The step and name labels drawn into an offscreen frame (`render --labels`, issue 21 point 9):
// with Dear ImGui's font atlas and draw lists and the workbench's font, exactly as the workbench
// draws them over its view (label_drawing.h), so the one text rasteriser serves both. Headless:
// ImGui needs no window, only the GL context that is current. It works in an ImGui context of
// its own, put back as it was afterwards, so a render in a process whose workbench has one
// leaves that alone.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "ui/plan/balloon_layout.h"

struct ImGuiContext;

namespace dismantle::ui {

class OffscreenLabels {
 public:
  OffscreenLabels(int width, int height);  // needs the GL context current
  ~OffscreenLabels();
  OffscreenLabels(const OffscreenLabels&) = delete;
  OffscreenLabels& operator=(const OffscreenLabels&) = delete;

  // Places `labels` as balloons beside `drawn` (what the picture shows, balloon_layout.h), else
  // spreads them where they are, with this font's sizes, and draws them into `framebuffer`
  // (width × height pixels, rows as GL has them); returns each balloon's rectangle (x0, y0, x1, y1)
  // in image pixels, x right, y down.
  std::vector<Eigen::Vector4f> draw(unsigned framebuffer, std::vector<ScreenLabel>& labels,
                                    const std::optional<ShownRects>& drawn);

 private:
  int width_, height_;
  ImGuiContext* previous_;
  ImGuiContext* context_;
};

}  // namespace dismantle::ui
