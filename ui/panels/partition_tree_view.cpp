// The partition tree as the planner holds it (§3.4.1.1, §4.2.2), below the focus partition: a
// breadcrumb P0 > ... > focus with a step-to-parent button on top, then the focus's children
// (the working set) with theirs. Click selects a partition (Ctrl adds), double-click enters it
// (a part: frames it), the context menu edits: focus, required, fuse the selected siblings,
// collapse, flatten, clear the designated action, and the part flags fixed / separator.
// Partitions imported from the file read by the file's names ("l-bracket-assembly_1").
#include "ui/panels/partition_tree_view.h"

#include <imgui.h>

#include <algorithm>

#include "ui/panels/panel_widgets.h"
#include "ui/plan/focus.h"
#include "ui/workbench/workbench.h"

namespace dismantle::ui {
namespace {

// The selected partitions, when they can be fused: two or more siblings below P0 or below one
// fused partition.
bool fusable(const PartitionTree& t, const std::vector<int>& sel) {
  if (sel.size() < 2) return false;
  const int parent = t.node(sel.front()).parent;
  return std::all_of(sel.begin(), sel.end(), [&](int x) { return t.valid(x) && t.node(x).parent == parent; });
}

void contextMenu(Workbench& wb, PlanSession& s, int x) {
  const PartitionTree& t = s.planner().tree();
  const PartitionNode& n = t.node(x);
  if (ImGui::MenuItem("Focus", "Enter", false, focusable(t, x) && x != wb.focusPartition())) wb.setFocus(x);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Show its children as the working set (§4.2.2)");
  if (ImGui::MenuItem("Step to parent", "Backspace", false, wb.focusPartition() != PartitionTree::kRoot))
    wb.focusParent();
  ImGui::Separator();
  // The partition as a whole (a fused one); the selected parts' own flags follow below, where
  // "Required" with its R shortcut is the part-level one (issue 21: the menu listed it twice).
  if (x != PartitionTree::kRoot && ImGui::MenuItem("Partition required", nullptr, n.required))
    wb.setPartitionRequired(x, !n.required);
  const auto& sel = wb.selectedPartitions();
  if (ImGui::MenuItem("Fuse selected", nullptr, false, fusable(t, sel))) wb.fusePartitions(sel);
  if (ImGui::MenuItem("Fuse selected and every copy", nullptr, false, fusable(t, sel))) wb.fusePartitionsLike(sel);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Also every other set of the same parts shifted elsewhere (e.g. each bolt stack)");
  const bool inner = x != PartitionTree::kRoot && !t.isLeaf(x);
  if (ImGui::MenuItem("Collapse", nullptr, false, inner)) wb.collapsePartition(x);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Its children move up to its parent; the partition goes");
  if (ImGui::MenuItem("Flatten", nullptr, false, inner || x == PartitionTree::kRoot)) wb.flattenPartition(x);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Every part below becomes its direct child");
  if (ImGui::MenuItem("Clear designated action", nullptr, false, n.designated.has_value())) wb.clearDesignation(x);
  ImGui::Separator();
  if (!wb.selection().empty()) ImGui::TextDisabled("Selected parts");
  partFlagMenu(wb);
}

// The focus path, each step a button that focuses it, and "Up" (Backspace, Alt+Up).
void breadcrumb(Workbench& wb, PlanSession& s) {
  const std::vector<int> path = wb.focusPath();
  ImGui::BeginDisabled(path.size() < 2);
  if (ImGui::ArrowButton("##up", ImGuiDir_Up)) wb.focusParent();
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("Step to the parent (Backspace, Alt+Up)");
  for (std::size_t i = 0; i < path.size(); ++i) {
    ImGui::SameLine();
    if (i > 0) {
      ImGui::TextDisabled(">");
      ImGui::SameLine();
    }
    const int x = path[i];
    const std::string& name = s.planner().tree().node(x).name;  // the file's, for imported partitions
    const std::string shown = x == PartitionTree::kRoot ? std::string("P0") : !name.empty() ? name : "P" + std::to_string(x);
    const std::string label = shown + "##crumb" + std::to_string(x);
    if (i + 1 == path.size())
      ImGui::TextUnformatted(shown.c_str());
    else if (ImGui::SmallButton(label.c_str()))
      wb.setFocus(x);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s", x == PartitionTree::kRoot ? "whole assembly" : s.label(x).c_str());
  }
  ImGui::Separator();
}

}  // namespace

void drawPartitionTree(Workbench& wb, PlanSession& s) {
  const PartitionTree& t = s.planner().tree();
  breadcrumb(wb, s);
  // Iterative depth-first walk with an explicit stack: deep trees cannot overflow anything.
  struct Item {
    int id;
    bool pop;
  };
  std::vector<Item> stack{{wb.focusPartition(), false}};
  const auto& sel = wb.selectedPartitions();
  while (!stack.empty()) {
    const Item it = stack.back();
    stack.pop_back();
    if (it.pop) {
      ImGui::TreePop();
      continue;
    }
    const int x = it.id;
    const PartitionNode& n = t.node(x);
    const bool leaf = t.isLeaf(x);
    const bool selected = std::find(sel.begin(), sel.end(), x) != sel.end();
    ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_SpanAvailWidth | ImGuiTreeNodeFlags_OpenOnArrow;
    if (leaf) flags |= ImGuiTreeNodeFlags_Leaf | ImGuiTreeNodeFlags_NoTreePushOnOpen;
    if (selected) flags |= ImGuiTreeNodeFlags_Selected;
    // The file's top-level subassemblies open at first, so its structure shows (issue 21).
    if (!n.name.empty() && n.parent == wb.focusPartition()) flags |= ImGuiTreeNodeFlags_DefaultOpen;
    bool required = x != PartitionTree::kRoot;
    for (int q : n.parts) required = required && wb.document().isRequired(q);
    // The swatch is the colour the view draws it in: the focus's children by their index (§4.2.2).
    const auto& siblings = t.node(wb.focusPartition()).children;
    const auto childAt = std::find(siblings.begin(), siblings.end(), x);
    const bool focusChild = wb.focusPartition() != PartitionTree::kRoot && childAt != siblings.end();
    colourSwatch(required     ? kRequiredRed
                 : focusChild ? focusChildColour(int(childAt - siblings.begin()))
                 : leaf       ? groupColour(s.assembly().parts[std::size_t(x - 1)].group)
                              : Eigen::Vector4f(0.85f, 0.85f, 0.85f, 1));
    ImGui::SameLine();
    if (x == wb.focusPartition()) ImGui::SetNextItemOpen(true);  // the working set is always shown
    std::string label = x == PartitionTree::kRoot ? "P0  whole assembly" : s.label(x);
    if (x == wb.focusPartition() && x != PartitionTree::kRoot) label = "focus: " + label;
    if (!leaf) label += "  (" + std::to_string(n.parts.size()) + ")";
    const bool open = ImGui::TreeNodeEx(reinterpret_cast<void*>(std::intptr_t(x)), flags, "%s", label.c_str());
    if (ImGui::IsItemClicked() && !ImGui::IsItemToggledOpen())
      wb.selectPartition(x, ImGui::GetIO().KeyCtrl || ImGui::GetIO().KeyShift);
    if (ImGui::IsItemHovered() && ImGui::IsMouseDoubleClicked(0)) {
      if (focusable(t, x) && x != wb.focusPartition())
        wb.setFocus(x);  // §4.2.2: enter it
      else
        wb.fitView(true);
    }
    if (ImGui::BeginPopupContextItem()) {
      if (!selected) wb.selectPartition(x, false);
      contextMenu(wb, s, x);
      ImGui::EndPopup();
    }
    if (n.required || n.designated) {
      const char* badge = n.required && n.designated ? "required  designated" : n.required ? "required" : "designated";
      ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - ImGui::CalcTextSize(badge).x - 4);
      ImGui::TextColored(n.required ? ImVec4(0.95f, 0.35f, 0.30f, 1) : ImVec4(1, 0.8f, 0.3f, 1), "%s", badge);
    } else if (leaf) {
      partBadges(wb.document(), x - 1);
    }
    if (open && !leaf) {
      stack.push_back({x, true});
      // In file order (by first part), not by id: imported partitions get ids innermost first.
      std::vector<int> kids = n.children;
      std::sort(kids.begin(), kids.end(), [&](int a, int b) { return t.node(a).parts.front() < t.node(b).parts.front(); });
      for (auto c = kids.rbegin(); c != kids.rend(); ++c) stack.push_back({*c, false});
    }
  }
}

}  // namespace dismantle::ui
