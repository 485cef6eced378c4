#include "ui/workbench/offscreen_labels.h"

#include <glad/gl.h>

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "ui/plan/balloon_layout.h"
#include "ui/plan/label_drawing.h"
#include "ui/workbench/theme.h"

namespace dismantle::ui {

OffscreenLabels::OffscreenLabels(int width, int height)
    : width_(width), height_(height), previous_(ImGui::GetCurrentContext()), context_(ImGui::CreateContext()) {
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  io.DisplaySize = ImVec2(float(width), float(height));
  addWorkbenchFont();
  ImGui_ImplOpenGL3_Init("#version 450");
  ImGui::SetCurrentContext(previous_);
}

OffscreenLabels::~OffscreenLabels() {
  ImGui::SetCurrentContext(context_);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(context_);
  ImGui::SetCurrentContext(previous_);
}

std::vector<Eigen::Vector4f> OffscreenLabels::draw(unsigned framebuffer, std::vector<ScreenLabel>& labels,
                                                   const std::optional<ShownRects>& drawn) {
  ImGui::SetCurrentContext(context_);
  ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
  ImGui_ImplOpenGL3_NewFrame();  // builds the font atlas's texture the first time
  ImGui::NewFrame();
  const LabelMetrics m = currentLabelMetrics();
  if (drawn)
    placeBalloons(labels, *drawn, float(width_), float(height_), m.charWidth, m.lineHeight);
  else
    spreadLabels(labels, m.charWidth, m.lineHeight);
  std::vector<Eigen::Vector4f> rects = drawScreenLabels(*ImGui::GetForegroundDrawList(), 0, 0, labels);
  ImGui::Render();
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, width_, height_);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  ImGui::SetCurrentContext(previous_);
  return rects;
}

}  // namespace dismantle::ui
