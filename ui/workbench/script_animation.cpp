// The script commands of the animation view (thesis §4.2.5): on and off, choosing a phase,
// stepping as Space and Right do, and holding an animation at a given time, so screenshots of a
// moving partition are the same on every run.
#include <cstdlib>
#include <string>

#include "engine/core/error.h"
#include "ui/workbench/animation_view.h"
#include "ui/workbench/script_commands.h"
#include "ui/workbench/workbench.h"

namespace dismantle::ui {
namespace {

double number(const std::string& text, const std::string& what) {
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (text.empty() || !end || *end != '\0' || !(x >= 0)) throw Error(what + ": '" + text + "' is not a number ≥ 0");
  return x;
}

void requireOn(const Workbench& wb, const std::string& what) {
  if (!wb.animationShown()) throw Error(what + ": the animation view is off (animation on)");
}

}  // namespace

bool runAnimationCommand(Workbench& wb, const ScriptCommand& c) {
  const auto& a = c.args;
  if (c.name == "animation") {
    if (a[0] != "on" && a[0] != "off") throw Error("animation on|off, got '" + a[0] + "'");
    wb.setAnimation(a[0] == "on");
    if (wb.animationShown() != (a[0] == "on")) throw Error("animation " + a[0] + " was refused (see the log)");
  } else if (c.name == "phase") {
    requireOn(wb, "phase");
    const double k = number(a[0], "phase");
    if (k != double(int(k)) || int(k) >= wb.animation().phaseCount())
      throw Error("phase " + a[0] + ": the plan has phases 0.." + std::to_string(wb.animation().phaseCount() - 1));
    wb.selectPhase(int(k));
  } else if (c.name == "next") {
    requireOn(wb, "next");
    wb.runShortcut("Space");
  } else if (c.name == "animate") {
    requireOn(wb, "animate");
    wb.animatePhase();
  } else if (c.name == "animate-step") {
    requireOn(wb, "animate-step");
    const std::string& t = a[0];
    const bool percent = !t.empty() && t.back() == '%';
    const double x = number(percent ? t.substr(0, t.size() - 1) : t, "animate-step");
    wb.holdAnimation(percent ? x / 100.0 * wb.animation().period() : x);
  } else {
    return false;
  }
  return true;
}

}  // namespace dismantle::ui
