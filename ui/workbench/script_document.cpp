// The script commands that edit the document outside the planner: the preprocessing parameters
// (as the Preprocessing panel does, through the same undoable command), whether models are
// preprocessed as they open, and the view's background (as the Display panel does).
#include <cstdlib>

#include "engine/core/error.h"
#include "ui/workbench/script_commands.h"
#include "ui/workbench/workbench.h"

namespace dismantle::ui {
namespace {

// "R,G,B" with each in 0..1.
Eigen::Vector3f colour(const std::string& text) {
  Eigen::Vector3f c;
  const char* at = text.c_str();
  for (int i = 0; i < 3; ++i) {
    char* end = nullptr;
    c[i] = std::strtof(at, &end);
    if (end == at || !(c[i] >= 0 && c[i] <= 1) || (i < 2 ? *end != ',' : *end != '\0'))
      throw Error("background: a colour is R,G,B with each in 0..1, got '" + text + "'");
    at = end + 1;
  }
  return c;
}

void setParam(Workbench& wb, const std::string& name, const std::string& v) {
  PreprocessParams p = wb.document().params;
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  const bool number = end && *end == '\0' && !v.empty();
  if (name == "backend")
    p.backend = v;
  else if (name == "tolerance" && v == "off")
    p.tolerance = PreprocessParams::kToleranceOff;
  else if (!number)
    throw Error("param " + name + ": '" + v + "' is not a number");
  else if (name == "sigma")
    p.sigma = x;
  else if (name == "tolerance")
    p.tolerance = x;  // < 0: the default
  else if (name == "lambda")
    p.lambda = int(x);
  else if (name == "fov")
    p.fovDeg = x;
  else if (name == "res")
    p.res = int(x);
  else if (name == "contact")
    p.contactD = x;
  else if (name == "stops")
    p.stops = int(x);
  else if (name == "deflection") {
    if (!wb.document().tessellated()) throw Error("param deflection: the open model is not STEP or IGES");
    Tessellation t = wb.document().tessellation;
    t.deflection = x;
    if (const std::string problem = t.problem(); !problem.empty()) throw Error("param deflection: " + problem);
    return wb.retessellate(t);
  } else
    throw Error("unknown parameter '" + name + "'");
  wb.setPreprocessParams(p, name);
}

}  // namespace

bool runDocumentCommand(Workbench& wb, const ScriptCommand& c) {
  const auto& a = c.args;
  if (c.name == "param") {
    setParam(wb, a[0], a[1]);
  } else if (c.name == "autopreprocess") {
    if (a[0] != "on" && a[0] != "off") throw Error("autopreprocess on|off, got '" + a[0] + "'");
    wb.setAutoPreprocess(a[0] == "on");
  } else if (c.name == "background") {
    wb.setBackground(colour(a[0]), colour(a[1]));
  } else {
    return false;
  }
  return true;
}

}  // namespace dismantle::ui
