#pragma once
// The contact graph overlay (§3.3.2, SPEC §1.2): a tube between the box centres of every pair of
// touching parts and a node on each part, in the workbench (C) and `dismantle render --contacts`.
#include "engine/assembly/assembly.h"
#include "engine/preprocess/static_info.h"
#include "ui/render/overlay_renderer.h"

namespace dismantle::ui {

void addContactGraph(OverlayRenderer& overlay, const Assembly& assembly, const StaticInfo& info);

}  // namespace dismantle::ui
