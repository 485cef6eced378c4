#pragma once
// Which world axis is up in the planning view (issue 5: the Z-up press lay on its side). glTF
// defines +Y. Other formats define nothing reliable (OBJ none; our samples and many CAD exports
// are Z-up, Inventor-derived files Y-up), so the assembly decides: it stands on the side where
// the most area faces down at the bottom of its box — the face it would rest on, like a base
// plate. The Display panel overrides the choice; it is saved with the workspace.
#include "engine/assembly/assembly.h"
#include "ui/render/camera.h"

namespace dismantle::ui {

UpAxis upAxisFor(const Assembly& assembly);

// Area facing −axis within the lowest 5% of the box along that axis (0 = x, 1 = y, 2 = z).
double restingArea(const Assembly& assembly, int axis);

}  // namespace dismantle::ui
