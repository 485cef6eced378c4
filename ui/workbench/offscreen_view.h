#pragma once
// `dismantle render`: one view of a disassembly problem, rendered headless (EGL) into a PNG, with
// the same renderer, appearance rules and overlays as the workbench: the planning view, or the
// explosion preview (§3.4.4.1, §4.2.4) with its static motion blur and guidelines, or the
// animation view's preview of one phase (§4.2.5.3) with its visual cues.
#include <optional>
#include <string>
#include <vector>

#include "ui/plan/screen_labels.h"
#include "ui/render/camera.h"
#include "ui/render/motion_blur_params.h"
#include "engine/session/document.h"

namespace dismantle::ui {

struct ViewRequest {
  std::string view = "planning";  // planning | explosion | phase:K (the animation view's preview of phase K)
  std::string output;
  std::optional<std::string> style;  // transparent | opaque | involved; default the workspace's, else opaque
  std::string camera = "iso";        // iso | front | back | left | right | top | bottom
  std::vector<std::string> required, selected;  // part names, added to the document's problem
  int width = 1280, height = 800;
  bool contacts = false;  // the contact graph (needs static information)
  bool ground = false;    // the ground grid under what is shown
  // The labels drawn into the picture, as the workbench shows them (label_drawing.h): each
  // step's number and partition name (planning, explosion), each moving partition's name (phase:K).
  bool labels = false;
  MotionBlurParams blur = kDefaultExplosionBlur;  // explosion only; frames 0 = sharp
};

struct RenderReport {
  bool planned = false;  // the document has a planner
  bool solved = false;
  std::size_t steps = 0, problems = 0;
  std::vector<std::string> cues;  // phase:K: per actor its visual cue (none, ring, ring+closeup)
  // Where the moving partitions are drawn, in image pixels (x right, y down), for labels laid over
  // the picture (instructions.h): phase:K, each actor at the end of its path, named; explosion,
  // each step's partition where it is exploded to, numbered by its step (1 = first removed). With
  // `labels`, the ones drawn (numbered and named, also in the planning view), spread apart.
  std::vector<ScreenLabel> labels;
  std::vector<Eigen::Vector4f> labelRects;  // with labels: each drawn balloon (x0, y0, x1, y1), in the labels' order
  OrbitCamera camera;  // the camera it was drawn with (fitted to what is shown)
};

// Checks the request, applies it to `doc` (required parts go into its planner when it has one),
// draws and writes the PNG. `viewJson`: a workspace's view settings (style, up axis). Throws
// dismantle::Error (InputError naming doc.path for unknown part names).
RenderReport renderViewToPng(const ViewRequest& request, Document& doc, const std::string& viewJson = "{}");

// The view preset `render --camera` and `plan --explode --camera` name; throws Error for others.
ViewPreset presetNamed(const std::string& name);

// The views `render` knows, for its usage checks before anything is loaded; throws Error for
// unknown names and a phase:K without a number.
void checkRenderView(const std::string& view);

}  // namespace dismantle::ui
