// Partition tree (§3.4.1.1, §4.2.2). Once there is static information, the planner's tree with
// its editing (partition_tree_view.cpp); before that, P0 with its parts below, flat or by part
// group. Selecting here selects in the view; the context menu sets required / fixed / separator.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cctype>

#include "ui/panels/panel.h"
#include "ui/panels/panel_widgets.h"
#include "ui/panels/partition_tree_view.h"
#include "ui/workbench/workbench.h"

namespace dismantle::ui {
namespace {

bool matches(const std::string& name, const std::string& filter) {
  if (filter.empty()) return true;
  auto lower = [](std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
  };
  return lower(name).find(lower(filter)) != std::string::npos;
}

class PartsPanel final : public Panel {
 public:
  const char* id() const override { return "parts"; }
  std::string title() const override { return "Partitions"; }
  DockEdge defaultEdge() const override { return DockEdge::Left; }

  void draw(Workbench& wb) override {
    const Document& doc = wb.document();
    if (!doc.hasModel()) {
      ImGui::TextDisabled("No model open.");
      return;
    }
    ImGui::SetNextItemWidth(-90);
    ImGui::InputTextWithHint("##filter", "Filter parts", &filter_);
    ImGui::SameLine();
    ImGui::Checkbox("Groups", &byGroup_);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Show parts under their part groups (§3.3.3)");
    ImGui::Separator();
    ImGui::BeginChild("tree");
    if (PlanSession* session = wb.planSession(); session && filter_.empty() && !byGroup_) {
      drawPartitionTree(wb, *session);
      ImGui::EndChild();
      return;
    }
    const Assembly& as = *doc.assembly;
    const std::string rootLabel = "P0  whole assembly  (" + std::to_string(as.parts.size()) + " parts)";
    ImGui::SetNextItemOpen(true, ImGuiCond_Once);
    if (ImGui::TreeNodeEx(rootLabel.c_str(), ImGuiTreeNodeFlags_SpanAvailWidth)) {
      if (byGroup_) {
        for (const PartGroup& g : as.groups) {
          if (std::none_of(g.members.begin(), g.members.end(),
                           [&](int p) { return matches(as.parts[p].name, filter_); }))
            continue;
          if (g.members.size() == 1) {
            partRow(wb, g.members.front());
            continue;
          }
          const std::string label = "Group " + std::to_string(g.index) + "  (" + std::to_string(g.members.size()) +
                                    " identical parts)##g" + std::to_string(g.index);
          colourSwatch(groupColour(g.index));
          ImGui::SameLine();
          if (ImGui::TreeNodeEx(label.c_str(), ImGuiTreeNodeFlags_SpanAvailWidth)) {
            for (int p : g.members)
              if (matches(as.parts[p].name, filter_)) partRow(wb, p);
            ImGui::TreePop();
          }
        }
      } else {
        std::vector<int> shown;
        for (const Part& p : as.parts)
          if (matches(p.name, filter_)) shown.push_back(p.index);
        ImGuiListClipper clipper;  // thousands of parts stay cheap
        clipper.Begin(int(shown.size()));
        while (clipper.Step())
          for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) partRow(wb, shown[std::size_t(i)]);
      }
      ImGui::TreePop();
    }
    ImGui::EndChild();
  }

 private:
  void partRow(Workbench& wb, int p) {
    const Document& doc = wb.document();
    const auto& sel = wb.selection();
    const bool selected = std::find(sel.begin(), sel.end(), p) != sel.end();
    ImGui::PushID(p);
    colourSwatch(doc.isRequired(p) ? kRequiredRed : groupColour(doc.assembly->parts[std::size_t(p)].group));
    ImGui::SameLine();
    if (ImGui::Selectable(doc.partName(p).c_str(), selected, ImGuiSelectableFlags_AllowItemOverlap))
      wb.selectPart(p, ImGui::GetIO().KeyCtrl || ImGui::GetIO().KeyShift);
    if (ImGui::IsItemHovered() && ImGui::IsMouseDoubleClicked(0)) {
      wb.selectPart(p, false);
      wb.fitView(true);
    }
    if (ImGui::BeginPopupContextItem()) {
      if (!selected) wb.selectPart(p, false);
      partFlagMenu(wb);
      ImGui::EndPopup();
    }
    partBadges(doc, p);
    ImGui::PopID();
  }

  std::string filter_;
  bool byGroup_ = false;
};

}  // namespace

std::unique_ptr<Panel> makePartsPanel() { return std::make_unique<PartsPanel>(); }

}  // namespace dismantle::ui
