#include "ui/workbench/offscreen_view.h"

#include <map>

#include "engine/core/error.h"
#include "engine/io/load.h"
#include "ui/render/gl_context.h"
#include "ui/render/png_writer.h"
#include "ui/render/scene_renderer.h"
#include "ui/workbench/appearance.h"
#include "ui/workbench/up_axis.h"

namespace dismantle::ui {

void renderViewToPng(const ViewRequest& r) {
  if (r.output.empty()) throw Error("render: no output file (-o OUT.png)");
  if (r.width < 16 || r.height < 16 || r.width > 8192 || r.height > 8192)
    throw Error("render: image size must be between 16 and 8192 pixels");
  if (r.view != "planning")
    throw Error("render: --view " + r.view +
                " needs the planner's disassembly path, which this build does not have yet");
  RenderStyle style;
  if (!parseStyle(r.style, style))
    throw Error("render: unknown style '" + r.style + "' (transparent, opaque, involved)");
  static const std::map<std::string, ViewPreset> presets = {{"iso", ViewPreset::Iso},      {"front", ViewPreset::Front},
                                                            {"back", ViewPreset::Back},    {"left", ViewPreset::Left},
                                                            {"right", ViewPreset::Right},  {"top", ViewPreset::Top},
                                                            {"bottom", ViewPreset::Bottom}};
  const auto preset = presets.find(r.camera);
  if (preset == presets.end()) throw Error("render: unknown camera '" + r.camera + "'");

  Document doc;
  doc.path = r.model;
  doc.assembly = std::make_shared<Assembly>(loadAssembly(r.model));
  doc.required.assign(doc.assembly->parts.size(), 0);
  auto find = [&](const std::string& name) {
    const auto p = doc.assembly->findPart(name);
    if (!p) throw InputError(r.model, "no part named '" + name + "'");
    return *p;
  };
  AppearanceInput in;
  in.style = style;
  for (const auto& n : r.required) doc.required[std::size_t(find(n))] = 1;
  for (const auto& n : r.selected) in.selection.push_back(find(n));
  for (const auto& n : r.fixed) {
    find(n);
    doc.params.fixed.push_back(n);
  }

  auto context = createHeadlessContext(r.width, r.height);
  SceneRenderer scene;
  scene.setAssembly(doc.assembly.get());
  scene.parts()->setAppearance(computeAppearance(doc, in));
  OrbitCamera camera;
  camera.zUp = upAxisFor(*doc.assembly) == UpAxis::Z;  // upright, as the workbench shows it
  camera.sceneRadius = float(doc.assembly->diameter * 0.5);
  camera.setPreset(preset->second);
  camera.fit(doc.assembly->bbox, float(r.width) / float(r.height));
  scene.render(camera, r.width, r.height);
  writePng(r.output, scene.target().read());
}

}  // namespace dismantle::ui
