// Preprocessing (SPEC §1.3, §3): the parameters σ, λ, α, res, D, stops, directions and backend,
// and a STEP / IGES model's tessellation (issue 13: it makes the meshes preprocessing works on);
// run / cancel; one progress bar per pipeline stage; what the last run produced; loading progress.
#include <imgui.h>

#include <cmath>

#include "engine/preprocess/backend.h"
#include "engine/preprocess/pipeline.h"
#include "ui/panels/panel.h"
#include "ui/workbench/workbench.h"

namespace dismantle::ui {
namespace {

class PreprocessPanel final : public Panel {
 public:
  const char* id() const override { return "preprocess"; }
  std::string title() const override { return "Preprocessing"; }
  DockEdge defaultEdge() const override { return DockEdge::Right; }

  void draw(Workbench& wb) override {
    const Document& doc = wb.document();
    loadingBar(wb);
    if (!doc.hasModel()) {
      ImGui::TextDisabled("No model open.");
      return;
    }
    const bool running = wb.preprocessing();
    // Edited on a copy: a change goes through the workbench's command (undoable, the document
    // marked modified), named by the parameter so one slider dragged is one edit.
    PreprocessParams p = doc.params;
    const char* changed = nullptr;
    const auto edited = [&](bool c, const char* what) {
      if (c) changed = what;
    };
    ImGui::BeginDisabled(running || wb.loading());
    ImGui::PushItemWidth(-130);
    if (doc.tessellated()) tessellation(wb, doc);
    // τ (SPEC §3.2): model units; the default follows the assembly's size, "off" is the thesis.
    const double L = doc.assembly->diameter;
    int mode = p.toleranceOff() ? 2 : p.tolerance < 0 ? 0 : 1;
    const std::string automatic = "tolerance = " + std::to_string(kDefaultToleranceOfL) + "·L";
    const char* modes[] = {automatic.c_str(), "tolerance  τ", "tolerance off (σ only)"};
    if (ImGui::Combo("interference", &mode, modes, 3)) {
      p.tolerance = mode == 0 ? -1.0 : mode == 2 ? PreprocessParams::kToleranceOff : p.toleranceFor(L);
      if (mode == 1 && !std::isfinite(p.tolerance)) p.tolerance = kDefaultToleranceOfL * L;
      changed = "tolerance";
    }
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Steps interfering with the original meshes by more than τ are infeasible;\n"
                        "each part shrinks by at most τ/2. Default %.4g here.", kDefaultToleranceOfL * L);
    if (mode == 1) {
      float t = float(p.tolerance);
      if (ImGui::InputFloat("tolerance  τ", &t, 0, 0, "%.5g")) p.tolerance = std::max(0.0f, t), changed = "tolerance";
    }
    float sigma = float(p.sigma), fov = float(p.fovDeg);
    if (ImGui::SliderFloat("shrink limit  σ", &sigma, 0.0f, 0.1f, "%.3f")) p.sigma = sigma, changed = "sigma";
    edited(ImGui::SliderInt("iterations  λ", &p.lambda, 0, 60), "lambda");
    if (ImGui::SliderFloat("frustum angle  α°", &fov, 0.0f, 10.0f, "%.2f")) p.fovDeg = fov, changed = "fov";
    int res = p.res;
    if (ImGui::SliderInt("samples  res", &res, 1, 7)) {
      p.res = res % 2 ? res : res + 1;  // odd, so the centre sample is the direction itself
      changed = "res";
    }
    bool autoD = p.contactD < 0;
    if (ImGui::Checkbox("contact D = 0.001·L", &autoD)) {
      p.contactD = autoD ? -1.0 : 0.001 * doc.assembly->diameter;
      changed = "contact";
    }
    if (!autoD) {
      float d = float(p.contactD);
      if (ImGui::InputFloat("contact  D", &d, 0, 0, "%.5g")) p.contactD = std::max(0.0f, d), changed = "contact";
    }
    edited(ImGui::SliderInt("stops  n", &p.stops, 2, 1023), "stops");
    const char* backends[] = {"auto", "cpu", "cuda"};
    int backend = p.backend == "cpu" ? 1 : p.backend == "cuda" ? 2 : 0;
    if (ImGui::Combo("backend", &backend, backends, 3)) p.backend = backends[backend], changed = "backend";
    ImGui::PopItemWidth();
    if (ImGui::TreeNode("Extra directions")) {
      int erase = -1;
      for (std::size_t i = 0; i < p.extraDirections.size(); ++i) {
        const Vec3& d = p.extraDirections[i];
        ImGui::Text("(%.3f, %.3f, %.3f)", d.x(), d.y(), d.z());
        ImGui::SameLine();
        ImGui::PushID(int(i));
        if (ImGui::SmallButton("remove")) erase = int(i);
        ImGui::PopID();
      }
      if (erase >= 0) p.extraDirections.erase(p.extraDirections.begin() + erase), changed = "remove direction";
      ImGui::SetNextItemWidth(-60);
      ImGui::InputFloat3("##newdir", newDirection_);
      ImGui::SameLine();
      const Vec3 v(newDirection_[0], newDirection_[1], newDirection_[2]);
      ImGui::BeginDisabled(v.norm() < 1e-9);
      if (ImGui::Button("add")) p.extraDirections.push_back(v.normalized()), changed = "add direction";
      ImGui::EndDisabled();
      ImGui::TreePop();
    }
    ImGui::TextDisabled("%zu fixed, %zu separators (mark them in Partitions)", p.fixed.size(), p.separators.size());
    ImGui::EndDisabled();
    if (changed) wb.setPreprocessParams(p, changed);
    const std::string problem = p.validate();
    if (!problem.empty()) ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "%s", problem.c_str());

    ImGui::Spacing();
    if (running) {
      if (ImGui::Button("Cancel", ImVec2(120, 0))) wb.cancelPreprocess();
    } else {
      ImGui::BeginDisabled(!problem.empty());
      if (ImGui::Button(doc.info ? "Run again" : "Run preprocessing", ImVec2(160, 0))) wb.runPreprocess();
      ImGui::EndDisabled();
    }
    stageBars(wb);
    result(wb);
  }

 private:
  // A long STEP read reports each shape it tessellates; Cancel keeps the open document.
  static void loadingBar(Workbench& wb) {
    const BackgroundTask* task = wb.loadTask();
    if (!task || !task->running()) return;
    const auto stages = task->progress().stages();
    const double f = stages.empty() ? 0.0 : stages.back().fraction;
    ImGui::ProgressBar(float(f), ImVec2(-1, 0), stages.empty() ? "loading" : stages.back().name.c_str());
    ImGui::BeginDisabled(task->cancelRequested());
    if (ImGui::Button("Cancel loading", ImVec2(160, 0))) wb.cancelLoading();
    ImGui::EndDisabled();
    ImGui::Separator();
  }

  // Shown as a fraction of each part's size, applied when the field is left (each change loads
  // the model again, so not at every keystroke).
  void tessellation(Workbench& wb, const Document& doc) {
    ImGui::TextUnformatted("Tessellation (STEP/IGES)");
    if (!editingDeflection_) deflection_ = doc.tessellation.deflection;
    ImGui::InputDouble("deflection × size", &deflection_, 0, 0, "%.6g");
    editingDeflection_ = ImGui::IsItemActive();
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("How closely the triangles follow the model's curved surfaces: at most this\n"
                        "fraction of each part's size away from them (0.001 = a thousandth).\n"
                        "Smaller is finer: more triangles, slower preprocessing. Between 0 and 0.1.\n"
                        "Changing it loads the model again; results are kept per deflection.");
    if (ImGui::IsItemDeactivatedAfterEdit()) {
      Tessellation t = doc.tessellation;
      t.deflection = deflection_;
      if (t.problem().empty()) wb.retessellate(t);
      else deflection_ = doc.tessellation.deflection;
    }
    ImGui::Separator();
  }

  static void stageBars(Workbench& wb) {
    // Only while a run goes on: a cancelled or failed run's bars would say "shrinking 45 %"
    // beside results that are the previous ones (or none); the result below says what is there.
    const BackgroundTask* task = wb.preprocessTask();
    if (!task || !task->running()) return;
    const auto stages = task->progress().stages();
    for (int i = 0; i < kPipelineStageCount; ++i) {
      const std::string name = kPipelineStages[i];
      double f = 0;  // stages after the one running are at 0
      for (const auto& s : stages)
        if (s.name.size() >= name.size() && s.name.compare(s.name.size() - name.size(), name.size(), name) == 0)
          f = s.fraction;
      char label[64];
      std::snprintf(label, sizeof label, "%s  %3.0f%%", name.c_str(), 100 * f);
      ImGui::ProgressBar(float(f), ImVec2(-1, 0), label);
    }
  }

  static void result(Workbench& wb) {
    const Document& doc = wb.document();
    if (!doc.info) {
      ImGui::TextDisabled("Not preprocessed yet.");
      return;
    }
    const StaticInfo& info = *doc.info;
    ImGui::Separator();
    std::size_t singular = 0, dual = 0;
    for (const PartActions& a : info.actions) singular += a.singular.size(), dual += a.dual.size();
    ImGui::Text("backend %s", info.backendUsed.c_str());
    if (wb.lastPreprocessSeconds() > 0) {
      ImGui::SameLine();
      ImGui::TextDisabled("  %.2f s", wb.lastPreprocessSeconds());
    }
    ImGui::Text("%zu contacts, %zu inseparable pairs", info.contacts.size(), info.unities.size());
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Contacts: pairs of parts that touch (closer than D).\n"
                        "Inseparable pairs: parts no evaluated motion separates; the planner moves each such\n"
                        "cluster as one block (thesis: unities, §3.4.1.1).");
    ImGui::Text("%zu straight + %zu two-step removal motions", singular, dual);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Straight: one translation to infinity (thesis: singular actions).\n"
                        "Two-step: a short first move, then a second direction (thesis: dual translations).");
    ImGui::TextDisabled("τ %.4g  σ %.3f  λ %d  α %.2f°  res %d  D %.4g  n %d", info.params.tolerance, info.params.sigma,
                        info.params.lambda, info.params.fovDeg, info.params.res, info.params.contactD, info.params.stops);
    for (const std::string& w : info.warnings) ImGui::TextColored(ImVec4(1, 0.8f, 0.35f, 1), "%s", w.c_str());
  }

  float newDirection_[3] = {0, 0, 1};
  double deflection_ = 0.001;  // as typed, until the field is left
  bool editingDeflection_ = false;
};

}  // namespace

std::unique_ptr<Panel> makePreprocessPanel() { return std::make_unique<PreprocessPanel>(); }

}  // namespace dismantle::ui
