// `dismantle render FILE|WORKSPACE --view planning|explosion|phase:K -o out.png` (SPEC §6): headless
// (EGL) rendering of one view into a PNG. FILE is a model, a static-information file or a
// workspace (render_input.h); the view is drawn as the workbench draws it (offscreen_view.h).
#include <cstdio>

#include "app/args.h"
#include "app/commands.h"
#include "app/load_options_arg.h"
#include "app/render_input.h"
#include "app/static_info_cli.h"
#include "engine/core/error.h"
#include "ui/workbench/offscreen_view.h"

namespace dismantle::app {
namespace {

const char* kRenderHelp =
    "usage: dismantle render FILE -o OUT.png [options]\n"
    "  FILE                 a model (.iv .wrl .obj .gltf .glb .stp .igs), a static-information file or a workspace (.json);\n"
    "                       a model without cached static information is preprocessed first when the view\n"
    "                       needs a plan (explosion, phase:K, --require, --contacts, --style involved)\n"
    "  --view planning      the planning view (default): a workspace's required parts red, its style\n"
    "  --view explosion     the planner's explosion diagram (§3.4.4.1) with static motion blur and guidelines\n"
    "  --view phase:K       the animation view's preview of phase K (0 = the first, §4.2.5.3): its partitions\n"
    "                       red where they end, guidelines to their start, rings and close-ups for small ones\n"
    "  --blur N             motion blur frames of the explosion (default 16, 0 = sharp, at most 64)\n"
    "  --persistence P      how much of the earlier frames survives each frame, 0..1 (default 0.5)\n"
    "  --require NAME       a part that must be removed (repeatable); the plan is computed\n"
    "  --select NAME        highlight a part (repeatable); its partition's action gets its arrows\n"
    "  --fixed NAME         a fixed part (repeatable)\n"
    "  --flat-tree          ignore the file's subassemblies (one partition per part and the unities)\n"
    "  --tolerance T|off    interference tolerance in model units for a model preprocessed here\n"
    "                       (default: a fraction of the assembly diagonal, as in preprocess)\n"
    "  --style S            transparent | opaque | involved (default: the workspace's, else opaque)\n"
    "  --camera C           iso | front | back | left | right | top | bottom (default iso)\n"
    "  --ground             the ground grid under what is shown\n"
    "  --contacts           the contact graph (tubes between touching parts)\n"
    "  --labels             each step's number and partition name drawn in the picture, as the workbench\n"
    "                       shows them (planning, explosion; phase:K: its partitions' names): balloons in\n"
    "                       columns beside the parts, none covering another, leader lines to what they\n"
    "                       name (needs a plan)\n"
    "  --width W --height H image size in pixels (default 1280 x 800)\n"
    "%s"
    "exit status: 0 written (an unsolved plan is drawn too and said on stderr), 1 bad input, 2 bad usage\n";

}  // namespace

int runRender(const std::vector<std::string>& argv) {
  if (!argv.empty() && (argv[0] == "--help" || argv[0] == "-h")) {
    std::printf(kRenderHelp, kLoadOptionsHelp);
    return 0;
  }
  Args args(expandShortOptions(argv),
            withLoadOptions({"view", "output", "style", "camera", "require", "select", "fixed", "width", "height", "blur",
                             "persistence", "tolerance"}),
            {"contacts", "ground", "help", "flat-tree", "labels"});
  if (args.flag("help")) {
    std::printf(kRenderHelp, kLoadOptionsHelp);
    return 0;
  }
  if (args.positionals().size() != 1) throw UsageError{"render needs exactly one FILE"};
  ui::ViewRequest r;
  r.view = args.value("view").value_or("planning");
  r.output = args.value("output").value_or("");
  if (r.output.empty()) throw UsageError{"render needs -o OUT.png"};
  try {
    ui::checkRenderView(r.view);
  } catch (const Error& e) {
    throw UsageError{e.what()};
  }
  r.style = args.value("style");
  r.camera = args.value("camera").value_or("iso");
  r.required = args.values("require");
  r.selected = args.values("select");
  r.width = args.integer("width", 1280);
  r.height = args.integer("height", 800);
  r.contacts = args.flag("contacts");
  r.ground = args.flag("ground");
  r.labels = args.flag("labels");
  r.blur.frames = args.integer("blur", r.blur.frames);
  r.blur.persistence = float(args.number("persistence", r.blur.persistence));
  if (r.blur.frames < 0 || r.blur.frames > ui::MotionBlurParams::kMaxFrames)
    throw UsageError{"--blur N needs N in 0..64"};
  if (!(r.blur.persistence >= 0 && r.blur.persistence <= 1)) throw UsageError{"--persistence needs a value in 0..1"};
  if ((args.value("blur") || args.value("persistence")) && r.view != "explosion")
    throw UsageError{"--blur and --persistence are for --view explosion"};

  const bool needPlan = r.view == "explosion" || r.view.rfind("phase:", 0) == 0 || !r.required.empty() || r.contacts ||
                        r.labels || r.style == "involved";
  RenderInput input = loadRenderInput(args.positionals()[0], needPlan, args.values("fixed"), args.tolerance("tolerance", -1),
                                      args.flag("flat-tree"), tessellationArg(args));
  const ui::RenderReport report = ui::renderViewToPng(r, input.doc, input.viewJson);
  if (report.planned && !report.solved)
    std::fprintf(stderr, "dismantle: the plan is not solved (%zu problems); drawn as far as it goes\n",
                 report.problems);
  if (r.view == "explosion" && report.steps == 0)
    std::fprintf(stderr, "dismantle: nothing is exploded: the plan removes no partition (no required parts?)\n");
  if (!report.cues.empty()) {
    std::string line;
    for (const std::string& c : report.cues) line += (line.empty() ? "" : ", ") + c;
    std::fprintf(stderr, "dismantle: visual cues of the phase's partitions: %s\n", line.c_str());
  }
  std::fprintf(stderr, "dismantle: wrote %s\n", r.output.c_str());
  return 0;
}

}  // namespace dismantle::app
