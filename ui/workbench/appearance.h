#pragma once
// How each part looks in the planning view: colour by part group (members of a group share a
// hue, so groups are visible at a glance; inside a focus partition by child instead), required
// parts red (SPEC §5), fixed parts slate, separators bronze, and the rendering styles of §4.2.6: transparent (everything see-through but
// what matters), opaque, involved (only parts that take part in the disassembly stay opaque).
// Required, selected and diagnosed parts are also drawn through the parts that hide them (x-ray).
#include <vector>

#include "ui/render/part_appearance.h"
#include "engine/session/document.h"

namespace dismantle::ui {

enum class RenderStyle { Transparent, Opaque, Involved };
const char* styleName(RenderStyle style);
bool parseStyle(const std::string& name, RenderStyle& style);

struct AppearanceInput {
  RenderStyle style = RenderStyle::Opaque;
  std::vector<int> selection;      // part indices
  std::vector<char> involved;      // per part: in the current disassembly path (empty: none yet)
  std::vector<char> problem;       // per part: diagnosis highlight (empty: none)
  std::vector<char> inFocus;       // per part: inside the focus partition (empty: all)
  std::vector<int> focusChild;     // per part: index of the focus's child holding it, −1 outside (empty: P0)
  std::vector<char> hidden;        // per part: hidden by the user, not drawn or picked (empty: none)
  float transparentAlpha = 0.22f;
  // Required parts in red (the planning view). The animation view keeps red for the partitions
  // that move, so there a required part that stays is coloured like its group.
  bool requiredRed = true;
};

inline const Eigen::Vector4f kRequiredRed{0.86f, 0.13f, 0.11f, 1.0f};
inline constexpr float kContextAlpha = 0.08f;  // parts outside the focus partition, where shown

Eigen::Vector4f groupColour(int group);
// Inside a focus partition (§4.2.2) its children are told apart by colour, stable by child index:
// a qualitative palette of clearly different hues, none near the required red or selection cyan.
Eigen::Vector4f focusChildColour(int childIndex);
std::vector<PartAppearance> computeAppearance(const Document& doc, const AppearanceInput& in);

}  // namespace dismantle::ui
