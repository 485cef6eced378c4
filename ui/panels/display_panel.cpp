// Display settings: rendering style (§4.2.6), see-through amount, overlays, camera presets.
#include <imgui.h>

#include "ui/panels/panel.h"
#include "ui/workbench/workbench.h"

namespace dismantle::ui {
namespace {

class DisplayPanel final : public Panel {
 public:
  const char* id() const override { return "display"; }
  std::string title() const override { return "Display"; }
  DockEdge defaultEdge() const override { return DockEdge::Right; }

  void draw(Workbench& wb) override {
    ImGui::TextDisabled("Rendering style");
    int style = int(wb.style());
    const char* labels[] = {"Transparent  (T)", "Opaque  (O)", "Involved  (I)"};
    for (int i = 0; i < 3; ++i)
      if (ImGui::RadioButton(labels[i], &style, i)) wb.setStyle(RenderStyle(i));
    ImGui::Spacing();
    bool contacts = wb.contactGraphShown();
    ImGui::BeginDisabled(!wb.document().info);
    if (ImGui::Checkbox("Contact graph  (C)", &contacts)) wb.toggleContactGraph();
    ImGui::EndDisabled();
    if (!wb.document().info && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
      ImGui::SetTooltip("Contacts are known after preprocessing");
    bool ground = wb.groundShown();
    if (ImGui::Checkbox("Ground grid  (G)", &ground)) wb.setGround(ground);
    bool problems = wb.showProblems();
    if (ImGui::Checkbox("Outline diagnosis problems", &problems)) wb.setShowProblems(problems);
    bool explode = wb.explosionShown();
    if (ImGui::Checkbox("Explosion preview  (E)", &explode)) wb.setExplosion(explode);
    // Static motion blur of the preview (thesis §4.2.4.2): the moved partitions leave a fading
    // trail of N ghosts from where they start.
    MotionBlurParams blur = wb.explosionBlur();
    ImGui::Indent();
    ImGui::SetNextItemWidth(150);
    bool changed = ImGui::SliderInt("Blur frames", &blur.frames, 0, MotionBlurParams::kMaxFrames,
                                    blur.frames == 0 ? "sharp" : "%d");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Frames of the explosion's motion blur (0: sharp)");
    ImGui::BeginDisabled(blur.frames == 0);
    ImGui::SetNextItemWidth(150);
    changed |= ImGui::SliderFloat("Persistence", &blur.persistence, 0.0f, 1.0f, "%.2f");
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
      ImGui::SetTooltip("How long the trail lasts: 0 only the final place, 1 every frame alike");
    ImGui::EndDisabled();
    ImGui::Unindent();
    if (changed) wb.setExplosionBlur(blur);
    ImGui::Spacing();
    ImGui::TextDisabled("Camera");
    int up = int(wb.upAxis());
    const char* ups[] = {"Up axis: from the model", "Up axis: +Y", "Up axis: +Z"};
    ImGui::SetNextItemWidth(220);
    if (ImGui::Combo("##up", &up, ups, 3)) wb.setUpAxis(UpAxis(up));
    const struct {
      const char* label;
      ViewPreset preset;
    } presets[] = {{"Iso", ViewPreset::Iso}, {"Front", ViewPreset::Front}, {"Right", ViewPreset::Right},
                   {"Top", ViewPreset::Top}, {"Back", ViewPreset::Back},   {"Left", ViewPreset::Left}};
    for (int i = 0; i < 6; ++i) {
      if (i % 3) ImGui::SameLine();
      if (ImGui::Button(presets[i].label, ImVec2(70, 0))) wb.setViewPreset(presets[i].preset);
    }
    if (ImGui::Button("Fit all  (F)", ImVec2(110, 0))) wb.fitView(false);
    ImGui::SameLine();
    if (ImGui::Button("Fit selection", ImVec2(110, 0))) wb.fitView(true);
    ImGui::Spacing();
    ImGui::TextDisabled("Background");
    // Edited on a copy and set through the workbench: undoable, saved with the workspace.
    Eigen::Vector3f top = wb.scene().look().backgroundTop, bottom = wb.scene().look().backgroundBottom;
    bool background = ImGui::ColorEdit3("Top", top.data(), ImGuiColorEditFlags_NoInputs);
    ImGui::SameLine();
    background |= ImGui::ColorEdit3("Bottom", bottom.data(), ImGuiColorEditFlags_NoInputs);
    if (background) wb.setBackground(top, bottom);
    ImGui::Spacing();
    ImGui::Separator();
    ImGui::TextDisabled("%s", wb.context().rendererName().c_str());
    ImGui::TextDisabled("frame %.1f ms", wb.frameMs());
  }
};

}  // namespace

std::unique_ptr<Panel> makeDisplayPanel() { return std::make_unique<DisplayPanel>(); }

}  // namespace dismantle::ui
