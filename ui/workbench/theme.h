#pragma once
namespace dismantle::ui {
// A calm dark theme with one accent colour, and DejaVu Sans when the system has it.
void applyTheme();
// Only the font: DejaVu Sans at 15 px with the panels' glyphs (Greek, arrows, operators) into the
// current context's atlas, when the system has it (else ImGui's default). Also for the labels
// `render --labels` draws (offscreen_labels.h), so they read as the workbench's do.
void addWorkbenchFont();
}  // namespace dismantle::ui
