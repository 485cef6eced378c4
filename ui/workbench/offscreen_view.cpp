#include "ui/workbench/offscreen_view.h"

#include <map>
#include <nlohmann/json.hpp>

#include "engine/core/error.h"
#include "engine/plan/plan_text.h"
#include "ui/plan/balloon_layout.h"
#include "ui/plan/contact_graph.h"
#include "ui/render/gl_context.h"
#include "ui/render/png_writer.h"
#include "ui/render/cue_pass.h"
#include "ui/render/scene_renderer.h"
#include "ui/workbench/animation_view.h"
#include "ui/workbench/appearance.h"
#include "ui/workbench/offscreen_labels.h"
#include "ui/workbench/scene_composition.h"
#include "ui/workbench/up_axis.h"

namespace dismantle::ui {

ViewPreset presetNamed(const std::string& name) {
  static const std::map<std::string, ViewPreset> presets = {{"iso", ViewPreset::Iso},      {"front", ViewPreset::Front},
                                                            {"back", ViewPreset::Back},    {"left", ViewPreset::Left},
                                                            {"right", ViewPreset::Right},  {"top", ViewPreset::Top},
                                                            {"bottom", ViewPreset::Bottom}};
  const auto it = presets.find(name);
  if (it == presets.end()) throw Error("unknown camera '" + name + "' (iso, front, back, left, right, top, bottom)");
  return it->second;
}

namespace {

// A workspace's saved view setting, if it has a usable one.
std::string savedView(const nlohmann::json& view, const char* key) {
  return view.is_object() && view.contains(key) && view[key].is_string() ? view[key].get<std::string>() : "";
}

// K of "phase:K"; −1 for the other views.
int phaseOfView(const std::string& view) {
  if (view.rfind("phase:", 0) != 0) return -1;
  const std::string k = view.substr(6);
  if (k.empty() || k.size() > 6 || k.find_first_not_of("0123456789") != std::string::npos)
    throw Error("render: --view phase:K needs K, the number of an animation phase (0 = the first), got '" + view + "'");
  return std::stoi(k);
}

}  // namespace

void checkRenderView(const std::string& view) {
  if (view == "planning" || view == "explosion" || phaseOfView(view) >= 0) return;
  throw Error("render: unknown view '" + view + "' (planning, explosion, phase:K)");
}

RenderReport renderViewToPng(const ViewRequest& r, Document& doc, const std::string& viewJson) {
  if (r.output.empty()) throw Error("render: no output file (-o OUT.png)");
  if (r.width < 16 || r.height < 16 || r.width > 8192 || r.height > 8192)
    throw Error("render: image size must be between 16 and 8192 pixels");
  checkRenderView(r.view);
  const nlohmann::json saved = nlohmann::json::parse(viewJson, nullptr, false);
  RenderStyle style = RenderStyle::Opaque;
  const std::string styleText = r.style.value_or(savedView(saved, "style"));
  if (!styleText.empty() && !parseStyle(styleText, style))
    throw Error("render: unknown style '" + styleText + "' (transparent, opaque, involved)");
  const ViewPreset preset = presetNamed(r.camera);
  const bool explosion = r.view == "explosion";
  const int phase = phaseOfView(r.view);
  if ((explosion || phase >= 0 || r.contacts || r.labels) && !doc.plan)
    throw InputError(doc.path, "no static information to plan with (the explosion, the phases, the contact graph "
                               "and the labels need it)");

  auto find = [&](const std::string& name) {
    const auto p = doc.assembly->findPart(name);
    if (!p) throw InputError(doc.path, "no part named '" + name + "'");
    return *p;
  };
  AppearanceInput in;
  in.style = style;
  in.requiredRed = phase < 0;  // in a phase preview red is for the partitions that move
  for (const auto& n : r.selected) in.selection.push_back(find(n));
  RenderReport report;
  std::vector<int> selectedPartitions;
  if (doc.plan) {
    Planner& planner = doc.plan->planner();
    for (const auto& n : r.required) find(n), planner.setRequired(*planner.partitionByPartName(n), true);
    for (int p : in.selection) selectedPartitions.push_back(doc.plan->topPartitionOf(p));
    const PlanResult& plan = doc.plan->plan();
    report = {true, plan.solved, plan.sequence.size(), plan.problems.size()};
    in.involved = doc.plan->involvedParts();
    in.problem = doc.plan->problemParts();  // outlined, as the workbench shows the diagnosis
  } else {
    for (const auto& n : r.required) doc.required[std::size_t(find(n))] = 1;
  }

  auto context = createHeadlessContext(r.width, r.height);
  SceneRenderer scene;
  scene.setAssembly(doc.assembly.get());
  std::vector<PartAppearance> look = computeAppearance(doc, in);
  // As the workbench composes its views (scene_composition.h).
  const bool zUp = upAxisOfView(*doc.assembly, viewJson) == UpAxis::Z;  // upright, as the workbench shows it
  ExplosionLayout layout;
  std::vector<AnimationPhase> phases;
  CuePass cues;
  if (phase >= 0) {
    // A phase preview (§4.2.5.3) as the animation view shows it: the phase's actors red at the
    // end of their paths, guidelines back to their start, their visual cues (§4.2.5.4).
    phases = phasesOf(*doc.plan);
    if (phase >= int(phases.size()))
      throw Error("render: --view " + r.view + ": the plan has " +
                  (phases.empty() ? std::string("no animation phases (no required parts?)")
                                  : "phases 0.." + std::to_string(phases.size() - 1)));
    const std::vector<Vec3> offsets = previewOffsets(phases[std::size_t(phase)]);
    composePhaseScene(scene, *doc.assembly, phases[std::size_t(phase)], look, offsets, true);
    cues.setSubjects(cueSubjects(phases[std::size_t(phase)], offsets));
    scene.setFrameExtra([&cues](SceneRenderer& s, const OrbitCamera& c, int w, int h) { cues.draw(s, c, w, h); });
    if (r.contacts) addContactGraph(scene.overlay(), *doc.assembly, *doc.info);
  } else {
    PlanningScene s{std::move(look), explosion,  r.blur, selectedPartitions, PartitionTree::kRoot, r.contacts,
                    {zUp, preset, float(r.width) / float(r.height)}};
    layout = composePlanningScene(scene, doc, s);
    look = std::move(s.look);
  }

  // Framed on what is shown and the floor under it, as the workbench's Fit All and ground.
  const AnimationPhase* shownPhase = phase >= 0 ? &phases[std::size_t(phase)] : nullptr;
  const ShownExtent extent = shownExtent(*doc.assembly, look, layout.bounds, shownPhase);
  OrbitCamera camera;
  camera.zUp = zUp;
  camera.setPreset(preset);
  camera.sceneRadius = float(std::max(0.5 * extent.box.diagonal(), 0.5 * doc.assembly->diameter));
  frameShown(camera, extent, float(r.width) / float(r.height));
  if (r.ground) scene.setGround(groundUnder(extent.ground, camera.zUp));
  scene.render(camera, r.width, r.height);
  report.camera = camera;
  for (const CueResult& c : cues.results()) report.cues.push_back(cueName(c.cue));
  // Labels at the centre of each moving partition's box where it is drawn.
  const float w = float(r.width), h = float(r.height);
  if (phase >= 0)
    for (const PhaseActor& a : phases[std::size_t(phase)].actors)
      placeLabel(*doc.assembly, a.parts, look, camera, w, h,
                 partitionName(doc.plan->planner().tree(), *doc.assembly, a.partition), report.labels);
  else if (explosion || r.labels)
    report.labels = stepLabels(doc.plan->plan(), doc.plan->planner().tree(), *doc.assembly, look, camera, w, h,
                               /*withNames=*/r.labels);
  if (r.labels) {
    OffscreenLabels pass(r.width, r.height);  // spread with the font it draws in
    std::optional<ShownRects> drawn = shownRects(*doc.assembly, look, camera, w, h);
    // A phase's cues are drawn over the picture too: balloons stay off its rings and close-ups.
    int insets = 0;
    for (const CueResult& c : cues.results()) {
      if (!drawn) break;
      if (c.ringRadius > 0)
        drawn->parts.emplace_back(c.pixel.x() - c.ringRadius, c.pixel.y() - c.ringRadius, c.pixel.x() + c.ringRadius,
                                  c.pixel.y() + c.ringRadius);
      if (!c.inset) continue;
      const Eigen::Vector4f in = insetRect(insets++, r.width, r.height);  // x, y, w, h
      drawn->parts.emplace_back(in[0] - 2, in[1] - 2, in[0] + in[2] + 2, in[1] + in[3] + 2);  // with its frame
    }
    report.labelRects = pass.draw(scene.target().resolvedFramebuffer(), report.labels, drawn);
  } else {
    spreadLabels(report.labels, 7.5f, 15.0f);  // the instructions page's 13 px labels
  }
  writePng(r.output, scene.target().read());
  return report;
}

}  // namespace dismantle::ui
