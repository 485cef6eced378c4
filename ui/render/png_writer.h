#pragma once
#include <string>

#include "ui/render/render_target.h"

namespace dismantle::ui {

// Writes image as PNG atomically (temp file + rename), so a failed write never leaves a broken
// file where a good one was (SPEC §8). Throws dismantle::Error naming the path.
void writePng(const std::string& path, const Image& image);

}  // namespace dismantle::ui
