// `dismantle [MODEL|WORKSPACE] [--script FILE] [--screenshot OUT.png]` (SPEC §6): the workbench.
// With no model it opens the bundled sample (SPEC §1.1), planned: base fixed, platen required,
// in the explosion preview, with a hint for what to try next (issue 14). Without a display it says so and
// renders headless instead (a PNG of the workbench, by default dismantle-sample.png here).
#include <cstdio>

#include "app/args.h"
#include "app/commands.h"
#include "ui/workbench/run_workbench.h"
#include "ui/workbench/script.h"

namespace dismantle::app {

int runWorkbenchCommand(const std::vector<std::string>& argv) {
  Args args(argv, {"script", "screenshot", "width", "height"}, {"headless", "help-script"});
  if (args.flag("help-script")) {
    std::printf("dismantle --script FILE: one command per line, # starts a comment\n%s", ui::scriptHelp());
    return 0;
  }
  if (args.positionals().size() > 1) throw UsageError{"the workbench opens one MODEL or WORKSPACE"};
  ui::WorkbenchOptions options;
  options.script = args.value("script").value_or("");
  // A script opens what it needs; otherwise the bundled sample is the default (SPEC §1.1).
  if (!args.positionals().empty())
    options.model = args.positionals()[0];
  else if (options.script.empty())
    options.model = defaultSamplePath(), options.firstRun = true;  // planned at once (issue 14)
  options.screenshot = args.value("screenshot").value_or("");
  options.headless = args.flag("headless");
  options.width = args.integer("width", 0);
  options.height = args.integer("height", 0);
  if (options.width < 0 || options.height < 0 || options.width > 8192 || options.height > 8192)
    throw UsageError{"--width/--height must be between 1 and 8192"};
  return ui::runWorkbench(options);
}

}  // namespace dismantle::app
