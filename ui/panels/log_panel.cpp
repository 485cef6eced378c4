// The log: what the workbench did, warnings from loaders and tasks, errors with their file.
#include <imgui.h>

#include "ui/panels/panel.h"
#include "ui/workbench/workbench.h"

namespace dismantle::ui {
namespace {

class LogPanel final : public Panel {
 public:
  const char* id() const override { return "log"; }
  std::string title() const override { return "Log"; }
  DockEdge defaultEdge() const override { return DockEdge::Bottom; }

  void draw(Workbench& wb) override {
    ImGui::BeginChild("entries", ImVec2(0, 0), false, ImGuiWindowFlags_HorizontalScrollbar);
    for (const LogEntry& e : wb.logEntries()) {
      const ImVec4 colour = e.level == LogEntry::Level::Error     ? ImVec4(1, 0.45f, 0.4f, 1)
                            : e.level == LogEntry::Level::Warning ? ImVec4(1, 0.8f, 0.35f, 1)
                                                                  : ImVec4(0.78f, 0.80f, 0.84f, 1);
      ImGui::TextDisabled("%7.2f", e.time);
      ImGui::SameLine();
      ImGui::TextColored(colour, "%s", e.text.c_str());
    }
    if (wb.logEntries().size() != shown_) {
      ImGui::SetScrollHereY(1.0f);  // follow new entries
      shown_ = wb.logEntries().size();
    }
    ImGui::EndChild();
  }

 private:
  std::size_t shown_ = 0;
};

}  // namespace

std::unique_ptr<Panel> makeLogPanel() { return std::make_unique<LogPanel>(); }

}  // namespace dismantle::ui
