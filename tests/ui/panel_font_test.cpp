// The panels write σ, λ, α, τ, Δ and a few symbols (issue 21): the font atlas must hold their
// glyphs, or ImGui draws "?" in their place.
#include <doctest/doctest.h>

#include <imgui.h>

#include "ui/render/gl_context.h"
#include "ui/workbench/workbench.h"

using namespace dismantle::ui;

TEST_CASE("the workbench font has the Greek letters and symbols the panels write") {
  auto context = createHeadlessContext(320, 240);
  Workbench wb(*context, "");
  wb.frame();
  const ImFontAtlas* atlas = ImGui::GetIO().Fonts;
  REQUIRE(atlas->Fonts.Size >= 1);
  const ImFont* font = atlas->Fonts[0];
  REQUIRE(font->ConfigData != nullptr);
  CAPTURE(font->ConfigData->Name);
  CHECK(std::string(font->ConfigData->Name).find("DejaVuSans") != std::string::npos);  // fonts-dejavu-core
  for (ImWchar c : {ImWchar(0x03C3), ImWchar(0x03BB), ImWchar(0x03B1), ImWchar(0x03C4), ImWchar(0x0394),
                    ImWchar(0x2212), ImWchar(0x2265), ImWchar(0x2192), ImWchar(0x00B7), ImWchar(0x2014),
                    ImWchar(0x00D7), ImWchar(0x00A7), ImWchar(0x00B0)}) {
    CAPTURE(int(c));
    CHECK(font->FindGlyphNoFallback(c) != nullptr);
  }
}
