#include "ui/workbench/shortcuts.h"

#include "engine/session/workspace_path.h"
#include "ui/workbench/animation_view.h"
#include "ui/workbench/file_dialog.h"
#include "ui/workbench/workbench.h"
// GLFW after glad (pulled in by workbench.h): only key codes are used here.
#include <GLFW/glfw3.h>

namespace dismantle::ui {

namespace {
void openDialog(Workbench& wb);
void saveDialog(Workbench& wb, bool as);
}  // namespace

const std::vector<Shortcut>& shortcuts() {
  static const std::vector<Shortcut> table = {
      {"Ctrl+O", GLFW_KEY_O, true, false, "Open a model", [](Workbench& wb) { openDialog(wb); }},
      {"Ctrl+Q", GLFW_KEY_Q, true, false, "Quit", [](Workbench& wb) { wb.requestQuitChecked(); }},
      {"Ctrl+S", GLFW_KEY_S, true, false, "Save the workspace", [](Workbench& wb) { saveDialog(wb, false); }},
      {"Ctrl+Shift+S", GLFW_KEY_S, true, true, "Save the workspace as", [](Workbench& wb) { saveDialog(wb, true); }},
      {"Ctrl+Z", GLFW_KEY_Z, true, false, "Undo a planning edit", [](Workbench& wb) { wb.undo(); }},
      {"Ctrl+Y", GLFW_KEY_Y, true, false, "Redo", [](Workbench& wb) { wb.redo(); }},
      {"E", GLFW_KEY_E, false, false, "Explosion preview on/off",
       [](Workbench& wb) { wb.setExplosion(!wb.explosionShown()); }},
      {"T", GLFW_KEY_T, false, false, "Style: transparent",
       [](Workbench& wb) { wb.setStyle(RenderStyle::Transparent); }},
      {"O", GLFW_KEY_O, false, false, "Style: opaque", [](Workbench& wb) { wb.setStyle(RenderStyle::Opaque); }},
      {"I", GLFW_KEY_I, false, false, "Style: involved", [](Workbench& wb) { wb.setStyle(RenderStyle::Involved); }},
      {"F", GLFW_KEY_F, false, false, "Fit the assembly (or the focus partition)",
       [](Workbench& wb) { wb.fitView(false); }},
      {"Shift+F", GLFW_KEY_F, false, true, "Fit the selection", [](Workbench& wb) { wb.fitView(true); }},
      {"C", GLFW_KEY_C, false, false, "Contact graph on/off", [](Workbench& wb) { wb.toggleContactGraph(); }},
      {"H", GLFW_KEY_H, false, false, "Hide the selection", [](Workbench& wb) { wb.hideParts(wb.selection()); }},
      {"Shift+H", GLFW_KEY_H, false, true, "Isolate the selection (hide the rest)",
       [](Workbench& wb) { wb.isolateParts(wb.selection()); }},
      {"Alt+H", GLFW_KEY_H, false, false, "Show all parts", [](Workbench& wb) { wb.showAllParts(); }, true},
      {"L", GLFW_KEY_L, false, false, "Step labels on/off (numbers and names of the plan's steps)",
       [](Workbench& wb) { wb.setLabels(!wb.labelsShown()); }},
      {"P", GLFW_KEY_P, false, false, "Perspective / orthographic projection",
       [](Workbench& wb) { wb.setOrthographic(!wb.orthographic()); }},
      {"G", GLFW_KEY_G, false, false, "Ground grid on/off", [](Workbench& wb) { wb.setGround(!wb.groundShown()); }},
      {"R", GLFW_KEY_R, false, false, "Required on/off for the selection",
       [](Workbench& wb) {
         if (wb.selection().empty()) return;
         const bool on = !wb.document().isRequired(wb.selection().front());
         wb.setRequired(wb.selection(), on);
       }},
      {"Escape", GLFW_KEY_ESCAPE, false, false, "Leave the animation view, else clear the selection",
       [](Workbench& wb) { wb.animationShown() ? wb.setAnimation(false) : wb.clearSelection(); }},
      // The animation view (§4.2.5): Space steps from preview to preview, Right animates the phase
      // shown and, while it animates, confirms it (then the next preview follows).
      {"A", GLFW_KEY_A, false, false, "Animation view on/off", [](Workbench& wb) { wb.setAnimation(!wb.animationShown()); }},
      {"Space", GLFW_KEY_SPACE, false, false, "Animation: next preview (confirms an animated phase)",
       [](Workbench& wb) { wb.animation().stage() == AnimationView::Stage::Animating ? wb.animatePhase() : wb.nextPreview(); }},
      {"Right", GLFW_KEY_RIGHT, false, false, "Animation: animate the phase shown (again: confirm it)",
       [](Workbench& wb) { wb.animatePhase(); }},
      {"Left", GLFW_KEY_LEFT, false, false, "Animation: previous preview", [](Workbench& wb) { wb.previousPreview(); }},
      // The focus partition (§4.2.2): enter the selected partition, step back out to its parent.
      {"Enter", GLFW_KEY_ENTER, false, false, "Focus: enter the selected partition",
       [](Workbench& wb) { wb.focusSelected(); }},
      {"Backspace", GLFW_KEY_BACKSPACE, false, false, "Focus: step to the parent",
       [](Workbench& wb) { wb.focusParent(); }},
      {"Alt+Up", GLFW_KEY_UP, false, false, "Focus: step to the parent", [](Workbench& wb) { wb.focusParent(); }, true},
      {"1", GLFW_KEY_1, false, false, "View: iso", [](Workbench& wb) { wb.setViewPreset(ViewPreset::Iso); }},
      {"2", GLFW_KEY_2, false, false, "View: front", [](Workbench& wb) { wb.setViewPreset(ViewPreset::Front); }},
      {"3", GLFW_KEY_3, false, false, "View: right", [](Workbench& wb) { wb.setViewPreset(ViewPreset::Right); }},
      {"4", GLFW_KEY_4, false, false, "View: top", [](Workbench& wb) { wb.setViewPreset(ViewPreset::Top); }},
      {"5", GLFW_KEY_5, false, false, "View: back", [](Workbench& wb) { wb.setViewPreset(ViewPreset::Back); }},
      {"6", GLFW_KEY_6, false, false, "View: left", [](Workbench& wb) { wb.setViewPreset(ViewPreset::Left); }},
      {"7", GLFW_KEY_7, false, false, "View: bottom", [](Workbench& wb) { wb.setViewPreset(ViewPreset::Bottom); }},
  };
  return table;
}

namespace {
void openDialog(Workbench& wb) {
  wb.guardUnsaved("opening another file", [&wb] {
    wb.fileDialog().open(
        FileDialog::Mode::Open, "Open model or workspace",
        {".obj", ".iv", ".wrl", ".gltf", ".glb", ".stp", ".step", ".igs", ".iges", ".json"},
        [&wb](const std::string& path) { wb.openFile(path); }, wb.settings().recentFiles,
        [](const std::filesystem::path& p) { return p.extension() != ".json" || isOpenableJson(p.string()); });
  });
}

void saveDialog(Workbench& wb, bool as) {
  if (!wb.planSession()) return;
  if (!as && !wb.document().workspacePath.empty()) {
    wb.saveWorkspaceAs(wb.document().workspacePath);
    return;
  }
  wb.fileDialog().open(FileDialog::Mode::Save, "Save workspace", {".json"},
                       [&wb](const std::string& path) { wb.saveWorkspaceAs(path); });
}
}  // namespace

}  // namespace dismantle::ui
