#pragma once
// `dismantle render`: one view of a model, rendered headless (EGL) into a PNG, with the same
// renderer and appearance rules as the workbench.
#include <string>
#include <vector>

namespace dismantle::ui {

struct ViewRequest {
  std::string model;
  std::string view = "planning";  // planning | explosion | phase:K
  std::string output;
  std::string style = "opaque";
  std::string camera = "iso";     // iso | front | back | left | right | top | bottom
  std::vector<std::string> required, selected, fixed;
  int width = 1280, height = 800;
  bool contacts = false;
};

// Throws dismantle::Error (InputError for bad files or unknown part names).
void renderViewToPng(const ViewRequest& request);

}  // namespace dismantle::ui
