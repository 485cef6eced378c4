// `dismantle instructions FILE|WORKSPACE [--require NAME]... -o DIR` (SPEC §6, issue 13): the plan
// as printed pages — DIR/index.html, DIR/instructions.json and one PNG per phase plus an overview
// (ui/workbench/instructions.h), rendered headless (EGL) as the workbench draws the views.
#include <cstdio>

#include "app/args.h"
#include "app/commands.h"
#include "app/load_options_arg.h"
#include "app/render_input.h"
#include "app/static_info_cli.h"
#include "engine/core/error.h"
#include "ui/workbench/instructions.h"

namespace dismantle::app {
namespace {

const char* kInstructionsHelp =
    "usage: dismantle instructions FILE -o DIR [options]\n"
    "  FILE                 a model, a static-information file or a workspace (.json), opened as `render`\n"
    "                       opens it (a model without cached static information is preprocessed first)\n"
    "  -o DIR               the folder for index.html, instructions.json, overview.png, phase_K.png\n"
    "  --require NAME       a part that must be removed (repeatable; a workspace brings its own)\n"
    "  --fixed NAME         a fixed part (repeatable)\n"
    "  --flat-tree          ignore the file's subassemblies (one partition per part and the unities)\n"
    "  --tolerance T|off    interference tolerance in model units for a model preprocessed here\n"
    "  --width W --height H size of every picture in pixels (default 960 x 640)\n"
    "%s"
    "exit status: 0 written (solved), 3 written but the plan is not solved, 1 bad input, 2 bad usage\n";

}  // namespace

int runInstructions(const std::vector<std::string>& argv) {
  if (!argv.empty() && (argv[0] == "--help" || argv[0] == "-h")) {
    std::printf(kInstructionsHelp, kLoadOptionsHelp);
    return 0;
  }
  Args args(expandShortOptions(argv), withLoadOptions({"output", "require", "fixed", "width", "height", "tolerance"}),
            {"help", "flat-tree"});
  if (args.flag("help")) {
    std::printf(kInstructionsHelp, kLoadOptionsHelp);
    return 0;
  }
  if (args.positionals().size() != 1) throw UsageError{"instructions needs exactly one FILE"};
  ui::InstructionsRequest r;
  r.dir = args.value("output").value_or("");
  if (r.dir.empty()) throw UsageError{"instructions needs -o DIR"};
  r.required = args.values("require");
  r.width = args.integer("width", r.width);
  r.height = args.integer("height", r.height);
  if (r.width < 64 || r.height < 64 || r.width > 8192 || r.height > 8192)
    throw UsageError{"--width and --height need 64..8192 pixels"};
  RenderInput input =
      loadRenderInput(args.positionals()[0], /*needPlan=*/true, args.values("fixed"), args.tolerance("tolerance", -1),
                      args.flag("flat-tree"), tessellationArg(args));
  const ui::InstructionsReport rep = ui::writeInstructions(r, input.doc, input.viewJson);
  std::fprintf(stderr, "dismantle: wrote %s/index.html: %zu steps in %zu phases%s\n", r.dir.c_str(), rep.steps,
               rep.phases, rep.solved ? "" : " (the plan is not solved: see its diagnosis on the page)");
  return rep.solved ? 0 : 3;
}

}  // namespace dismantle::app
