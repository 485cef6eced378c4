// Properties of the selection (§4.2.2 "status window"): what the part is, its flags, and —
// once preprocessing has run — its contacts and evaluated removal actions with their blockers.
#include <imgui.h>

#include <cmath>

#include "ui/panels/action_editor.h"
#include "ui/panels/panel.h"
#include "ui/panels/panel_widgets.h"
#include "ui/workbench/workbench.h"

namespace dismantle::ui {
namespace {

std::string dirText(const Vec3& d) {
  char s[64];
  std::snprintf(s, sizeof s, "(%+.2f, %+.2f, %+.2f)", d.x(), d.y(), d.z());
  return s;
}

class PropertiesPanel final : public Panel {
 public:
  const char* id() const override { return "properties"; }
  std::string title() const override { return "Properties"; }
  DockEdge defaultEdge() const override { return DockEdge::Right; }

  void draw(Workbench& wb) override {
    const Document& doc = wb.document();
    if (!doc.hasModel()) {
      ImGui::TextDisabled("No model open.");
      return;
    }
    const auto& sel = wb.selection();
    if (wb.planSession() && wb.editedPartition() > 0 &&
        !wb.planSession()->planner().tree().isLeaf(wb.editedPartition())) {
      partitionDetails(wb, wb.editedPartition());  // a fused partition
      return;
    }
    if (sel.empty() && wb.planSession() && wb.focusPartition() != PartitionTree::kRoot) {
      ImGui::TextDisabled("The focus partition (nothing selected):");
      partitionDetails(wb, wb.focusPartition());  // what the user is inside of (§4.2.2)
      return;
    }
    if (sel.empty()) {
      assemblySummary(doc);
      ImGui::Spacing();
      ImGui::TextDisabled("Click a part in the view, or pick one in Partitions.");
      return;
    }
    if (sel.size() > 1) {
      ImGui::Text("%zu parts selected", sel.size());
      ImGui::Separator();
      flagEditors(wb);
      return;
    }
    partDetails(wb, sel.front());
  }

 private:
  static void assemblySummary(const Document& doc) {
    const Assembly& as = *doc.assembly;
    ImGui::TextUnformatted("Assembly");
    if (beginPropertyTable("summary")) {
      propertyRow("file", "%s", as.file.c_str());
      propertyRow("format", "%s", as.format.c_str());
      propertyRow("parts", "%zu", as.parts.size());
      propertyRow("part groups", "%zu", as.groups.size());
      propertyRow("meshes", "%zu", as.meshes.size());
      propertyRow("triangles", "%zu", as.triangleCount());
      propertyRow("diameter L", "%.4g", as.diameter);
      int required = 0;
      for (int p = 0; p < doc.partCount(); ++p) required += doc.isRequired(p);
      propertyRow("required", "%d", required);
      propertyRow("fixed", "%zu", doc.params.fixed.size() + doc.params.separators.size());
      propertyRow("preprocessed", "%s", doc.info ? "yes" : "no");
      ImGui::EndTable();
    }
  }

  static void flagEditors(Workbench& wb) {
    const auto sel = wb.selection();
    const Document& doc = wb.document();
    bool req = doc.isRequired(sel.front()), fixed = doc.isFixed(sel.front()), sep = doc.isSeparator(sel.front());
    if (ImGui::Checkbox("Required", &req)) wb.setRequired(sel, req);
    ImGui::SameLine();
    if (ImGui::Checkbox("Fixed", &fixed)) wb.setFixed(sel, fixed);
    ImGui::SameLine();
    if (ImGui::Checkbox("Separator", &sep)) wb.setSeparator(sel, sep);
  }

  void partitionDetails(Workbench& wb, int x) {
    PlanSession& s = *wb.planSession();
    const PartitionNode& n = s.planner().tree().node(x);
    colourSwatch(n.required ? kRequiredRed : Eigen::Vector4f(0.85f, 0.85f, 0.85f, 1));
    ImGui::SameLine();
    if (n.name.empty())
      ImGui::Text("Partition P%d", x);
    else
      ImGui::Text("%s  (P%d, a subassembly of the file)", n.name.c_str(), x);  // issue 21
    ImGui::TextWrapped("%s", s.partNames(x, 12).c_str());
    ImGui::Separator();
    bool req = n.required;
    if (ImGui::Checkbox("Required", &req)) wb.setPartitionRequired(x, req);
    ImGui::SameLine();
    if (ImGui::Button("Collapse")) wb.collapsePartition(x);
    ImGui::SameLine();
    if (ImGui::Button("Flatten")) wb.flattenPartition(x);
    ImGui::TextDisabled("%zu parts, %zu children", n.parts.size(), n.children.size());
    if (ImGui::CollapsingHeader("Removal actions", ImGuiTreeNodeFlags_DefaultOpen)) editor_.draw(wb, x);
  }

  void partDetails(Workbench& wb, int p) {
    const Document& doc = wb.document();
    const Assembly& as = *doc.assembly;
    const Part& part = as.parts[std::size_t(p)];
    const PartGroup& group = as.groups[std::size_t(part.group)];
    colourSwatch(doc.isRequired(p) ? kRequiredRed : groupColour(part.group));
    ImGui::SameLine();
    ImGui::TextUnformatted(part.name.c_str());
    ImGui::Separator();
    flagEditors(wb);
    ImGui::Spacing();
    if (beginPropertyTable("part")) {
      const Aabb box = as.partBox(p);
      const Vec3 size = box.hi - box.lo;
      propertyRow("index", "%d", p);
      propertyRow("part group", "%d  (%zu members)", part.group, group.members.size());
      propertyRow("triangles", "%zu", group.shape.triangleCount());
      propertyRow("size", "%.4g x %.4g x %.4g", size.x(), size.y(), size.z());
      propertyRow("centre", "%s", dirText(box.center()).c_str());
      propertyRow("axes", "%s", group.axesFromFile ? "from the file's rotation" : "principal components");
      ImGui::EndTable();
    }
    if (!doc.info) {
      ImGui::Spacing();
      ImGui::TextDisabled("Removal actions appear after preprocessing.");
      return;
    }
    const StaticInfo& info = *doc.info;
    std::vector<int> touching;
    for (const auto& [a, b] : info.contacts)
      if (a == p || b == p) touching.push_back(a == p ? b : a);
    if (ImGui::CollapsingHeader(("Contacts (" + std::to_string(touching.size()) + ")###contacts").c_str())) {
      for (int q : touching)
        if (ImGui::Selectable(as.parts[std::size_t(q)].name.c_str())) wb.selectPart(q, false);
    }
    if (PlanSession* s = wb.planSession(); s && wb.editedPartition() > 0) {
      // The partition a click acts on: the part itself, or the fused partition holding it.
      const int x = wb.editedPartition();
      if (x != s->planner().tree().leafOf(p)) ImGui::TextDisabled("In partition %s", s->label(x).c_str());
      if (ImGui::CollapsingHeader("Removal actions", ImGuiTreeNodeFlags_DefaultOpen)) editor_.draw(wb, x);
      return;
    }
    if (std::size_t(p) >= info.actions.size()) return;
    const PartActions& acts = info.actions[std::size_t(p)];
    if (ImGui::CollapsingHeader("Removal actions", ImGuiTreeNodeFlags_DefaultOpen)) {
      if (acts.singular.empty() && acts.dual.empty()) ImGui::TextDisabled("none (fixed part)");
      if (beginPropertyTable("actions", ImGuiTableFlags_RowBg)) {
        for (const SingularAction& s : acts.singular)
          propertyRow(("S" + dirText(s.dir)).c_str(), "%zu blockers", s.blockers.size());
        for (const DualAction& d : acts.dual)
          propertyRow(("D" + dirText(d.primary)).c_str(), "then %s: %zu / %zu blockers", dirText(d.secondary).c_str(),
                      d.primaryBlockers.size(), d.secondaryBlockers.size());
        ImGui::EndTable();
      }
    }
  }
  ActionEditor editor_;
};

}  // namespace

std::unique_ptr<Panel> makePropertiesPanel() { return std::make_unique<PropertiesPanel>(); }

}  // namespace dismantle::ui
