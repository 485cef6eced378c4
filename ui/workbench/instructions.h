#pragma once
// `dismantle instructions` (issue 13, SPEC §6): the plan as pages a technician reads — DIR/index.html
// with an overview explosion picture (each step's partition numbered) and one picture per
// animation phase (its partitions red where they end, the rest see-through, guidelines back to
// where they start, every moved partition named on the picture), the steps in words beside each,
// and DIR/instructions.json with the same content:
//   {"model", "solved", "required":[names], "overview":"overview.png", "overview_labels":[label],
//    "phases":[{"index", "image", "labels":[label],
//               "steps":[{"step", "parts":[names], "action":{…}, "text", "interference",
//                         "interference_with", "within_tolerance", "note" (when it interferes)}]}],
//    "tolerance", "problems":[sentences]}
// Interference is measured on the original meshes (SPEC §3.2), as the Plan panel shows it.
// The labels are drawn into the pictures as `render --labels` draws them (balloons beside the parts
// with leader lines, balloon_layout.h; the overview's "k  name", a phase's names); each label in
// the JSON is {"text", "x", "y" (its centre), "anchor":[x, y] (what it names), "box":[x0, y0, x1, y1]
// (its balloon)}, in image pixels, x right, y down.
#include <string>
#include <vector>

#include "engine/session/document.h"

namespace dismantle::ui {

struct InstructionsRequest {
  std::string dir;                    // created if missing; its index.html, JSON and PNGs are replaced
  std::vector<std::string> required;  // part names, added to the document's problem
  int width = 960, height = 640;      // of every picture
};

struct InstructionsReport {
  bool solved = false;
  std::size_t phases = 0, steps = 0;
  std::vector<std::string> files;  // written, relative to dir
};

// Needs doc.plan (static information). Throws Error (InputError naming doc.path for unknown part
// names) before anything is written when the request cannot be met; an unsolved plan is written
// as far as it goes, with its diagnosis at the top of the page.
InstructionsReport writeInstructions(const InstructionsRequest& request, Document& doc,
                                     const std::string& viewJson = "{}");

}  // namespace dismantle::ui
