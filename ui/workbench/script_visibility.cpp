// The script commands of what the view shows (issue 21): hide, isolate, show-all, the projection
// and the section plane, so tests and demos reach them as the View menu does.
#include <cstdlib>
#include <string>

#include "engine/core/error.h"
#include "ui/workbench/script_commands.h"
#include "ui/workbench/workbench.h"

namespace dismantle::ui {

bool runVisibilityCommand(Workbench& wb, const ScriptCommand& c) {
  const auto& a = c.args;
  if (c.name == "hide" || c.name == "isolate") {
    if (!wb.document().hasModel()) throw Error(c.name + ": no model is open");
    const std::vector<int> parts = scriptParts(wb, a);
    if (parts.empty()) throw Error(c.name + ": no part named and none selected");
    c.name == "hide" ? wb.hideParts(parts) : wb.isolateParts(parts);
  } else if (c.name == "show-all") {
    wb.showAllParts();
  } else if (c.name == "projection") {
    if (a[0] != "perspective" && a[0] != "orthographic")
      throw Error("projection perspective|orthographic, got '" + a[0] + "'");
    wb.setOrthographic(a[0] == "orthographic");
  } else if (c.name == "labels") {
    if (a[0] != "on" && a[0] != "off") throw Error("labels on|off, got '" + a[0] + "'");
    wb.setLabels(a[0] == "on");
  } else if (c.name == "section") {
    Workbench::Section s;
    if (a[0] == "off") {
      if (a.size() > 1) throw Error("section off takes nothing more");
      wb.setSection(s);
      return true;
    }
    if (a[0] != "x" && a[0] != "y" && a[0] != "z") throw Error("section off|x|y|z, got '" + a[0] + "'");
    s.axis = a[0][0] - 'x';
    for (std::size_t i = 1; i < a.size(); ++i) {
      if (a[i] == "flip") {
        s.flip = true;
        continue;
      }
      char* end = nullptr;
      const double t = std::strtod(a[i].c_str(), &end);
      if (a[i].empty() || *end != '\0' || !(t >= 0 && t <= 1))
        throw Error("section " + a[0] + ": POSITION must be a number in 0..1 (or 'flip'), got '" + a[i] + "'");
      s.position = t;
    }
    wb.setSection(s);
  } else {
    return false;
  }
  return true;
}

}  // namespace dismantle::ui
