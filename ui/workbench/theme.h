#pragma once
namespace dismantle::ui {
// A calm dark theme with one accent colour, and DejaVu Sans when the system has it.
void applyTheme();
}  // namespace dismantle::ui
