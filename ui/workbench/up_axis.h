#pragma once
// Which world axis is up in the planning view (issue 5: the Z-up press lay on its side, the
// Y-up vise stood on the end of its bar). The file's conventions come first, the geometry
// second:
//   - Inventor and VRML define +Y up and their files were authored in viewers that show it:
//     always +Y. So is an OBJ whose header names such a source or a Y-up exporter (Blender).
//   - glTF defines +Y too, but CAD converters often write Z-up coordinates unchanged: +Y unless
//     a clear base faces down along Z (see baseFraction) and hardly anything along Y.
//   - OBJ without such a header, and anything else: +Z (CAD exports and our samples) unless a
//     base plate clearly faces down along Y.
// The Display panel overrides the choice; it is remembered per model and saved with the workspace.
#include <string>

#include "engine/assembly/assembly.h"
#include "ui/render/camera.h"

namespace dismantle::ui {

UpAxis upAxisFor(const Assembly& assembly);
// The up axis a workspace's view settings name ("up": "y"|"z"), else the model's (upAxisFor):
// what `render` and `instructions` show, as the workbench would. Never Auto.
UpAxis upAxisOfView(const Assembly& assembly, const std::string& viewJson);

// Area facing −axis within the lowest 5% of the box along that axis (0 = x, 1 = y, 2 = z).
double restingArea(const Assembly& assembly, int axis);
// restingArea over the box's footprint across that axis: near 1 for a base plate under
// everything, near 0 when the assembly would stand on a point or an edge.
double baseFraction(const Assembly& assembly, int axis);
// True when an OBJ header (its leading comment lines) says the coordinates come from a Y-up
// source: an Inventor/VRML conversion or Blender's exporter (Y up by default).
bool objHeaderSaysYUp(const std::string& header);

}  // namespace dismantle::ui
