#include "ui/workbench/appearance.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace dismantle::ui {

const char* styleName(RenderStyle style) {
  switch (style) {
    case RenderStyle::Transparent: return "transparent";
    case RenderStyle::Opaque: return "opaque";
    case RenderStyle::Involved: return "involved";
  }
  return "?";
}

bool parseStyle(const std::string& name, RenderStyle& style) {
  for (RenderStyle s : {RenderStyle::Transparent, RenderStyle::Opaque, RenderStyle::Involved})
    if (name == styleName(s)) {
      style = s;
      return true;
    }
  return false;
}

Eigen::Vector4f groupColour(int group) {
  // Muted engineering colours; none is close to the required red or the selection cyan.
  static const std::array<Eigen::Vector4f, 12> palette = {{
      {0.62f, 0.67f, 0.74f, 1}, {0.74f, 0.70f, 0.60f, 1}, {0.56f, 0.66f, 0.60f, 1}, {0.70f, 0.62f, 0.70f, 1},
      {0.78f, 0.76f, 0.70f, 1}, {0.52f, 0.60f, 0.70f, 1}, {0.66f, 0.72f, 0.56f, 1}, {0.76f, 0.66f, 0.56f, 1},
      {0.58f, 0.70f, 0.74f, 1}, {0.68f, 0.68f, 0.68f, 1}, {0.62f, 0.58f, 0.72f, 1}, {0.74f, 0.74f, 0.62f, 1},
  }};
  return palette[std::size_t(group) % palette.size()];
}

Eigen::Vector4f focusChildColour(int childIndex) {
  // Hues about 35 degrees apart at most saturations a CAD view tolerates; red (required) and cyan
  // (selection) are left out, and so is anything close to the grey of context ghosts.
  static const std::array<Eigen::Vector4f, 10> palette = {{
      {0.33f, 0.52f, 0.80f, 1},  // blue
      {0.93f, 0.72f, 0.22f, 1},  // amber
      {0.40f, 0.70f, 0.34f, 1},  // green
      {0.63f, 0.44f, 0.78f, 1},  // violet
      {0.92f, 0.55f, 0.28f, 1},  // orange
      {0.30f, 0.62f, 0.56f, 1},  // teal
      {0.86f, 0.50f, 0.72f, 1},  // pink
      {0.62f, 0.64f, 0.26f, 1},  // olive
      {0.64f, 0.48f, 0.34f, 1},  // brown
      {0.56f, 0.60f, 0.86f, 1},  // periwinkle
  }};
  return palette[std::size_t(std::max(childIndex, 0)) % palette.size()];
}

std::vector<PartAppearance> computeAppearance(const Document& doc, const AppearanceInput& in) {
  std::vector<PartAppearance> out(std::size_t(doc.partCount()));
  std::vector<char> selected(out.size(), 0);
  for (int p : in.selection)
    if (p >= 0 && p < int(out.size())) selected[std::size_t(p)] = 1;
  for (int p = 0; p < doc.partCount(); ++p) {
    PartAppearance& a = out[std::size_t(p)];
    const bool required = doc.isRequired(p);
    if (required && in.requiredRed)
      a.colour = kRequiredRed;
    else if (doc.isSeparator(p))
      a.colour = {0.70f, 0.52f, 0.30f, 1};
    else if (doc.isFixed(p))
      a.colour = {0.38f, 0.41f, 0.45f, 1};
    else if (!in.focusChild.empty() && in.focusChild[std::size_t(p)] >= 0)
      a.colour = focusChildColour(in.focusChild[std::size_t(p)]);
    else
      a.colour = groupColour(doc.assembly->parts[std::size_t(p)].group);
    a.selected = selected[std::size_t(p)] != 0;
    a.problem = !in.problem.empty() && in.problem[std::size_t(p)];
    const bool emphasised = required || a.selected || a.problem;
    // Issue 17: what the user works on is found even when other parts enclose it, in every style.
    a.xray = (required && in.requiredRed) || a.selected || a.problem;
    bool seeThrough = false;
    switch (in.style) {
      case RenderStyle::Opaque: break;
      case RenderStyle::Transparent: seeThrough = !emphasised; break;
      case RenderStyle::Involved:
        seeThrough = !emphasised && (in.involved.empty() || !in.involved[std::size_t(p)]);
        break;
    }
    if (!in.inFocus.empty() && !in.inFocus[std::size_t(p)]) {
      // Context outside the focus partition (§4.2.2, §4.2.6): a faint ghost in the opaque style, so
      // the working set stays in its place in the assembly; hidden in the transparent style, where
      // the working set is already see-through; in the involved style only the path's parts stay.
      a.selected = false;
      a.pickable = false;
      a.xray = false;
      a.colour.w() = kContextAlpha;
      const bool involved = !in.involved.empty() && in.involved[std::size_t(p)];
      a.visible = in.style == RenderStyle::Opaque || (in.style == RenderStyle::Involved && involved);
    } else if (seeThrough) {
      a.colour.w() = in.transparentAlpha;
    }
    if (!in.hidden.empty() && in.hidden[std::size_t(p)]) {
      a.visible = false;
      a.pickable = false;
      a.selected = false;
      a.xray = false;
    }
  }
  return out;
}

}  // namespace dismantle::ui
