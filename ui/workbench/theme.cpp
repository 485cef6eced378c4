#include "ui/workbench/theme.h"

#include <imgui.h>

#include <filesystem>

namespace dismantle::ui {

namespace {

// Latin-1 (ImGui's default) plus what the panels write: Greek (σ, λ, α, τ, Δ), punctuation
// (—, –, ·), arrows and mathematical operators (−, ≥, ≤, ×, ⊆). Without them those glyphs show
// as "?". The atlas keeps a pointer to the ranges, so they live as long as the program.
const ImWchar* panelGlyphRanges() {
  static const ImWchar ranges[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2000, 0x206F,
                                   0x2190, 0x21FF, 0x2200, 0x22FF, 0};
  return ranges;
}

}  // namespace

void addWorkbenchFont() {
  ImGuiIO& io = ImGui::GetIO();
  for (const char* font : {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                           "/usr/share/fonts/TTF/DejaVuSans.ttf"}) {
    std::error_code ec;
    if (std::filesystem::exists(font, ec)) {
      io.Fonts->AddFontFromFileTTF(font, 15.0f, nullptr, panelGlyphRanges());
      break;
    }
  }
}

void applyTheme() {
  addWorkbenchFont();
  ImGuiStyle& s = ImGui::GetStyle();
  ImGui::StyleColorsDark(&s);
  s.WindowRounding = 0.0f;
  s.ChildRounding = 3.0f;
  s.FrameRounding = 3.0f;
  s.PopupRounding = 3.0f;
  s.GrabRounding = 3.0f;
  s.TabRounding = 3.0f;
  s.ScrollbarRounding = 6.0f;
  s.WindowBorderSize = 0.0f;
  s.FrameBorderSize = 0.0f;
  s.WindowPadding = ImVec2(8, 8);
  s.FramePadding = ImVec2(7, 4);
  s.ItemSpacing = ImVec2(8, 5);
  s.IndentSpacing = 16.0f;
  s.ScrollbarSize = 12.0f;
  ImVec4* c = s.Colors;
  const ImVec4 bg(0.115f, 0.122f, 0.135f, 1.0f), panel(0.145f, 0.152f, 0.168f, 1.0f);
  const ImVec4 accent(0.20f, 0.56f, 0.80f, 1.0f), accentHot(0.28f, 0.66f, 0.90f, 1.0f);
  c[ImGuiCol_Text] = ImVec4(0.88f, 0.89f, 0.91f, 1);
  c[ImGuiCol_TextDisabled] = ImVec4(0.50f, 0.53f, 0.57f, 1);
  c[ImGuiCol_WindowBg] = panel;
  c[ImGuiCol_ChildBg] = ImVec4(0, 0, 0, 0);
  c[ImGuiCol_PopupBg] = ImVec4(0.13f, 0.14f, 0.155f, 0.98f);
  c[ImGuiCol_MenuBarBg] = bg;
  c[ImGuiCol_Border] = ImVec4(0.24f, 0.25f, 0.28f, 1);
  c[ImGuiCol_FrameBg] = ImVec4(0.20f, 0.21f, 0.235f, 1);
  c[ImGuiCol_FrameBgHovered] = ImVec4(0.25f, 0.265f, 0.29f, 1);
  c[ImGuiCol_FrameBgActive] = ImVec4(0.28f, 0.30f, 0.33f, 1);
  c[ImGuiCol_TitleBg] = bg;
  c[ImGuiCol_TitleBgActive] = bg;
  c[ImGuiCol_Button] = ImVec4(0.22f, 0.235f, 0.26f, 1);
  c[ImGuiCol_ButtonHovered] = ImVec4(0.27f, 0.29f, 0.32f, 1);
  c[ImGuiCol_ButtonActive] = accent;
  c[ImGuiCol_Header] = ImVec4(0.20f, 0.36f, 0.50f, 0.85f);
  c[ImGuiCol_HeaderHovered] = ImVec4(0.24f, 0.42f, 0.58f, 0.90f);
  c[ImGuiCol_HeaderActive] = accent;
  c[ImGuiCol_Tab] = ImVec4(0.16f, 0.17f, 0.19f, 1);
  c[ImGuiCol_TabHovered] = ImVec4(0.26f, 0.42f, 0.56f, 1);
  c[ImGuiCol_TabActive] = ImVec4(0.21f, 0.34f, 0.46f, 1);
  c[ImGuiCol_TabUnfocused] = c[ImGuiCol_Tab];
  c[ImGuiCol_TabUnfocusedActive] = c[ImGuiCol_TabActive];
  c[ImGuiCol_CheckMark] = accentHot;
  c[ImGuiCol_SliderGrab] = accent;
  c[ImGuiCol_SliderGrabActive] = accentHot;
  c[ImGuiCol_PlotHistogram] = accent;
  c[ImGuiCol_Separator] = ImVec4(0.22f, 0.23f, 0.26f, 1);
  c[ImGuiCol_SeparatorHovered] = accent;
  c[ImGuiCol_SeparatorActive] = accentHot;
  c[ImGuiCol_TableHeaderBg] = ImVec4(0.18f, 0.19f, 0.21f, 1);
  c[ImGuiCol_TableRowBgAlt] = ImVec4(1, 1, 1, 0.025f);
}

}  // namespace dismantle::ui
