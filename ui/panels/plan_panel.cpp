// Plan (SPEC §1.4, §4; thesis §3.4.2–3.4.3, §4.2.2): recomputed after every edit, so this panel
// only reads: solved or not, phase and step counts, the pruned sequence in removal order, and —
// when it fails — the diagnosis, whose partitions are outlined in the view. Undo / redo and the
// explosion preview live here too. Inside a focus partition (§4.2.2) it says how the plan removes
// the focus and lists the steps inside it (the plan of its children), or all steps on request.
#include <imgui.h>

#include "engine/plan/plan_text.h"
#include "ui/panels/panel.h"
#include "ui/plan/action_text.h"
#include "ui/plan/focus.h"
#include "ui/workbench/workbench.h"

namespace dismantle::ui {
namespace {

const ImVec4 kOverTolerance(1.0f, 0.62f, 0.25f, 1.0f);

class PlanPanel final : public Panel {
 public:
  const char* id() const override { return "plan"; }
  std::string title() const override { return "Plan"; }
  DockEdge defaultEdge() const override { return DockEdge::Right; }

  void draw(Workbench& wb) override {
    PlanSession* session = wb.planSession();
    if (!wb.document().hasModel()) {
      ImGui::TextDisabled("No model open.");
      return;
    }
    if (!session) {
      ImGui::TextDisabled(wb.preprocessing() ? "Planning starts when preprocessing is done."
                                             : "Preprocess the model to plan its disassembly.");
      return;
    }
    const Planner& planner = session->planner();
    ImGui::BeginDisabled(!wb.canUndo());
    if (ImGui::Button("Undo")) wb.undo();
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!wb.canRedo());
    if (ImGui::Button("Redo")) wb.redo();
    ImGui::EndDisabled();
    ImGui::SameLine();
    bool explode = wb.explosionShown();
    if (ImGui::Checkbox("Explosion", &explode)) wb.setExplosion(explode);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Preview the plan as an explosion diagram (§3.4.4.1)");

    const PlanResult& plan = session->plan();
    int required = 0;
    for (const PartitionNode& n : planner.tree().nodes()) required += n.alive && n.required;
    ImGui::Separator();
    if (required == 0) {
      ImGui::TextDisabled("Mark required parts (R, or the Partitions panel).");
      return;
    }
    // SPEC §3.2: a step above τ passes only because of shrinking; such a plan is not green.
    const std::size_t over = session->stepsOverTolerance();
    if (plan.solved && over == 0)
      ImGui::TextColored(ImVec4(0.45f, 0.85f, 0.5f, 1), "Solved");
    else if (plan.solved)
      ImGui::TextColored(kOverTolerance, "Solved on shrunk meshes only: %zu %s over the tolerance", over,
                         over == 1 ? "step" : "steps");
    else
      ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "Not solved");
    ImGui::SameLine();
    ImGui::TextDisabled("  %zu phases, %zu steps, %zu removals tried", plan.phases.size(), plan.sequence.size(),
                        plan.peeledCount());
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Phases: groups of steps that can happen at the same time. Steps: what the plan moves.\n"
                        "Removals tried: parts the search took off layer by layer to reach the required ones\n"
                        "(thesis: peeling, Alg. 4.1); the plan keeps only those in the way.");
    if (const std::size_t added = session->toleranceRelations(); added > 0) {
      ImGui::TextDisabled("%zu %s added where the original meshes interfere by more than the tolerance (%.4g)", added,
                          added == 1 ? "blocking relation" : "blocking relations", session->meter().tolerance());
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Shrinking let these motions pass; the real parts cannot (SPEC 3.2). The planner\n"
                          "treats them as blocked, so every step shown is feasible on the original meshes.");
    }
    if (wb.focusPartition() != PartitionTree::kRoot) focusSummary(wb, *session, plan);
    if (!plan.problems.empty() && ImGui::CollapsingHeader("Diagnosis", ImGuiTreeNodeFlags_DefaultOpen))
      problems(wb, *session, plan);
    if (!plan.suggestions.empty() && ImGui::CollapsingHeader("Suggestions", ImGuiTreeNodeFlags_DefaultOpen))
      suggestions(wb, *session, plan);
    else
      wb.previewSuggestion(-1);  // no row under the mouse
    if (plan.solved && !plan.inseparable.empty()) inseparable(wb, *session, plan);
    if (ImGui::CollapsingHeader("Sequence", ImGuiTreeNodeFlags_DefaultOpen)) sequence(wb, *session, plan);
  }

 private:
  static void partitionLink(Workbench& wb, PlanSession& s, int x, const char* id) {
    const bool selected = wb.editedPartition() == x;
    ImGui::PushID(id);
    ImGui::PushID(x);
    if (ImGui::Selectable(s.label(x).c_str(), selected, ImGuiSelectableFlags_SpanAllColumns))
      wb.selectPartition(x, false);
    ImGui::PopID();
    ImGui::PopID();
  }

  void focusSummary(Workbench& wb, PlanSession& s, const PlanResult& plan) {
    const int f = wb.focusPartition();
    const PartitionTree& t = s.planner().tree();
    std::size_t inside = 0;
    for (const SequenceStep& st : plan.sequence) inside += insideFocus(t, f, st.partition) && st.partition != f;
    ImGui::Text("Focus %s", s.label(f).c_str());
    const std::string steps = std::to_string(inside) + (inside == 1 ? " step" : " steps") + " inside it";
    const SequenceStep* step = s.stepOf(f);
    const std::string how = step ? "removed in phase " + std::to_string(step->phase) + " with " +
                                       chosenActionText(step->action) + "; " + steps
                                 : "not removed by the plan; " + steps;
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("%s", how.c_str());
    ImGui::PopStyleColor();
    ImGui::Checkbox("Only steps inside the focus", &insideOnly_);
  }

  // Issue 17: each problem leads with its sentence (engine/plan/plan_text.h); the partition link
  // and the per-action table are folded under it.
  static void problems(Workbench& wb, PlanSession& s, const PlanResult& plan) {
    const PartitionTree& tree = s.planner().tree();
    for (std::size_t i = 0; i < plan.problems.size(); ++i) {
      const Problem& p = plan.problems[i];
      ImGui::PushID(int(i));
      ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.62f, 0.25f, 1));
      ImGui::TextWrapped("%s", problemSentence(p, tree, s.assembly()).c_str());
      ImGui::PopStyleColor();
      if (ImGui::TreeNode("details", "%s, %zu actions", p.reason.c_str(), p.perAction.size())) {
        partitionLink(wb, s, p.partition, "p");
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        for (const BlockerGroup& g : groupByBlockers(p)) ImGui::TextWrapped("%s", blockerGroupText(g, tree, s.assembly()).c_str());
        ImGui::PopStyleColor();
        ImGui::TreePop();
      }
      ImGui::PopID();
    }
  }

  // Issue 12: the subassemblies that would leave as one; one click fuses one (undoable).
  static void suggestions(Workbench& wb, PlanSession& s, const PlanResult& plan) {
    if (ImGui::Button("Fuse all suggestions")) {
      wb.fuseAllSuggestions();
      return;  // the plan changed: draw the new one next frame
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Fuse the first suggestion of every stuck partition and plan again,\nuntil the plan is solved or nothing helps.");
    int hovered = -1;  // its parts are outlined in the view while the mouse is over it
    for (std::size_t i = 0; i < plan.suggestions.size(); ++i) {
      ImGui::PushID(int(i));
      if (ImGui::SmallButton("Fuse")) {
        wb.previewSuggestion(-1);
        wb.fuseSuggestion(i);
        ImGui::PopID();
        return;
      }
      if (ImGui::IsItemHovered()) hovered = int(i);
      ImGui::SameLine();
      ImGui::TextWrapped("%s", suggestionSentence(plan.suggestions[i], s.planner().tree(), s.assembly()).c_str());
      if (ImGui::IsItemHovered()) hovered = int(i);
      ImGui::PopID();
    }
    wb.previewSuggestion(hovered);
  }

  // The steps that take required parts out with parts they cannot be separated from.
  static void inseparable(Workbench& wb, PlanSession& s, const PlanResult& plan) {
    for (std::size_t i = 0; i < plan.inseparable.size(); ++i) {
      const InseparableSet& set = plan.inseparable[i];
      ImGui::PushID(int(i));
      ImGui::TextWrapped("%s", inseparableSentence(set, s.planner().tree(), s.assembly()).c_str());
      partitionLink(wb, s, set.target, "t");
      ImGui::PopID();
    }
  }

  void sequence(Workbench& wb, PlanSession& s, const PlanResult& plan) const {
    const int f = wb.focusPartition();
    const bool filter = insideOnly_ && f != PartitionTree::kRoot;
    const std::vector<StepInterference>& interference = s.interference();
    const double tolerance = s.meter().tolerance();
    if (!ImGui::BeginTable("sequence", 4,
                           ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_ScrollY,
                           ImVec2(0, 0)))
      return;
    ImGui::TableSetupColumn("phase", ImGuiTableColumnFlags_WidthFixed, 44);
    ImGui::TableSetupColumn("partition");
    ImGui::TableSetupColumn("action");
    ImGui::TableSetupColumn("interference");
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableHeadersRow();
    for (std::size_t i = 0; i < plan.sequence.size(); ++i) {
      const SequenceStep& st = plan.sequence[i];
      if (filter && !insideFocus(s.planner().tree(), f, st.partition)) continue;
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::Text("%d", st.phase);
      ImGui::TableNextColumn();
      partitionLink(wb, s, st.partition, "s");
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(chosenActionText(st.action).c_str());
      ImGui::TableNextColumn();
      const StepInterference& x = interference[i];
      if (x.depth > tolerance) {
        ImGui::PushStyleColor(ImGuiCol_Text, kOverTolerance);
        ImGui::TextWrapped("passes only because of shrinking: %s", interferenceText(x, s.assembly()).c_str());
        ImGui::PopStyleColor();
      } else if (x.depth > 0) {
        ImGui::TextDisabled("%.3g", x.depth);
        if (ImGui::IsItemHovered())
          ImGui::SetTooltip("%s: within the tolerance %.3g", interferenceText(x, s.assembly()).c_str(), tolerance);
      } else {
        ImGui::TextDisabled("0");
      }
    }
    ImGui::EndTable();
  }

  bool insideOnly_ = true;
};

}  // namespace

std::unique_ptr<Panel> makePlanPanel() { return std::make_unique<PlanPanel>(); }

}  // namespace dismantle::ui
