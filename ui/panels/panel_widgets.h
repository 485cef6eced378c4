#pragma once
// Small widgets shared by panels.
#include <Eigen/Core>

namespace dismantle {
struct Document;
}

namespace dismantle::ui {

class Workbench;

void colourSwatch(const Eigen::Vector4f& colour);
// "required / fixed / separator" badges at the right end of the current row.
void partBadges(const Document& doc, int part);
// Menu items that toggle the flags of the current selection.
void partFlagMenu(Workbench& wb);
// A property table: a label column as wide as its longest label (stretch sizing cut "part
// groups" to "part grou" at 1600×960 when a value was long) and a value column taking the rest.
// `flags`: more ImGuiTableFlags. End it with ImGui::EndTable when it returned true.
bool beginPropertyTable(const char* id, int flags = 0);
// A label column + value row helper for property tables.
void propertyRow(const char* label, const char* fmt, ...) __attribute__((format(printf, 2, 3)));

}  // namespace dismantle::ui
