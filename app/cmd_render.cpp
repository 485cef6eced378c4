// `dismantle render FILE|WORKSPACE --view planning|explosion|phase:K -o out.png` (SPEC §6):
// headless (EGL) rendering of one view into a PNG.
#include <cstdio>

#include "app/args.h"
#include "app/commands.h"
#include "ui/workbench/offscreen_view.h"

namespace dismantle::app {

int runRender(const std::vector<std::string>& argvIn) {
  std::vector<std::string> argv;
  for (std::size_t i = 0; i < argvIn.size(); ++i) argv.push_back(argvIn[i] == "-o" ? "--output" : argvIn[i]);
  Args args(argv, {"view", "output", "style", "camera", "require", "select", "fixed", "width", "height"}, {"contacts"});
  if (args.positionals().size() != 1) throw UsageError{"render needs exactly one FILE"};
  ui::ViewRequest r;
  r.model = args.positionals()[0];
  r.view = args.value("view").value_or("planning");
  r.output = args.value("output").value_or("");
  if (r.output.empty()) throw UsageError{"render needs -o OUT.png"};
  r.style = args.value("style").value_or("opaque");
  r.camera = args.value("camera").value_or("iso");
  r.required = args.values("require");
  r.selected = args.values("select");
  r.fixed = args.values("fixed");
  r.width = args.integer("width", 1280);
  r.height = args.integer("height", 800);
  r.contacts = args.flag("contacts");
  ui::renderViewToPng(r);
  std::fprintf(stderr, "dismantle: wrote %s\n", r.output.c_str());
  return 0;
}

}  // namespace dismantle::app
