#include "ui/workbench/instructions.h"

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/core/error.h"
#include "engine/plan/plan_json.h"
#include "engine/plan/plan_text.h"
#include "engine/store/atomic_file.h"
#include "ui/workbench/offscreen_view.h"
#include "ui/workbench/up_axis.h"

namespace dismantle::ui {
namespace {

std::string htmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// The balloons drawn into the picture: each one's centre, what its leader line points at and its
// rectangle (x0, y0, x1, y1), in the picture's pixels.
nlohmann::json labelsJson(const RenderReport& r) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t k = 0; k < r.labels.size(); ++k) {
    const ScreenLabel& l = r.labels[k];
    nlohmann::json label = {{"text", l.text}, {"x", l.x}, {"y", l.y}, {"anchor", {l.anchorX, l.anchorY}}};
    if (k < r.labelRects.size()) {
      const Eigen::Vector4f& b = r.labelRects[k];
      label["box"] = {b[0], b[1], b[2], b[3]};
    }
    out.push_back(label);
  }
  return out;
}

// The view's up axis as motionSentence wants it (2 = z, 1 = y): as the pictures show it.
int upAxisIndex(const Assembly& as, const std::string& viewJson) {
  return upAxisOfView(as, viewJson) == UpAxis::Z ? 2 : 1;
}

// A picture: its labels are in it, balloons with leader lines as `render --labels` draws them
// (issue 21 point 9: text laid over the picture by the page covered the parts it named and
// followed another layout than the workbench's).
std::string figureHtml(const std::string& image, int width, int height, const std::string& alt) {
  return "<figure class=\"shot\"><img src=\"" + htmlEscape(image) + "\" width=\"" + std::to_string(width) +
         "\" height=\"" + std::to_string(height) + "\" alt=\"" + htmlEscape(alt) + "\"></figure>\n";
}

const char* kStyle =
    "body{font-family:'DejaVu Sans',Arial,sans-serif;max-width:1100px;margin:24px auto;color:#1d2126;"
    "background:#fff}h1{font-size:22px}h2{font-size:18px;margin-top:32px;border-top:1px solid #ccd;"
    "padding-top:16px}.shot{position:relative;display:inline-block;margin:8px 0}.shot img{display:block;"
    "max-width:100%;height:auto;border:1px solid #ccd}ol.steps li{margin:4px 0}.problem{color:#a22}.note{color:#556}\n";

}  // namespace

InstructionsReport writeInstructions(const InstructionsRequest& req, Document& doc, const std::string& viewJson) {
  if (!doc.hasModel()) throw Error("instructions: no model");
  if (!doc.plan) throw InputError(doc.path, "no static information to plan with (preprocess it first)");
  for (const std::string& n : req.required)
    if (!doc.assembly->findPart(n)) throw InputError(doc.path, "no part named '" + n + "'");
  if (req.dir.empty()) throw Error("instructions: no output folder (-o DIR)");
  std::error_code ec;
  std::filesystem::create_directories(req.dir, ec);
  if (!std::filesystem::is_directory(req.dir)) throw Error("instructions: cannot create the folder " + req.dir);
  const std::string dir = req.dir;
  InstructionsReport report;

  // The overview: the explosion diagram, each step's partition numbered. It also puts the required
  // parts into the planner, which the phase pictures then use.
  ViewRequest overview;
  overview.view = "explosion";
  overview.output = dir + "/overview.png";
  overview.required = req.required;
  overview.width = req.width;
  overview.height = req.height;
  overview.labels = true;  // balloons in the picture, as `render --labels` draws them
  const RenderReport over = renderViewToPng(overview, doc, viewJson);
  report.files.push_back("overview.png");

  const PlanResult plan = doc.plan->plan();
  const PartitionTree& tree = doc.plan->planner().tree();
  const Assembly& as = *doc.assembly;
  const double delta = doc.plan->info().delta;
  const int up = upAxisIndex(as, viewJson);
  nlohmann::json j;
  j["model"] = doc.path;
  j["solved"] = plan.solved;
  j["required"] = nlohmann::json::array();
  for (int p = 0; p < doc.partCount(); ++p)
    if (doc.isRequired(p)) j["required"].push_back(as.parts[std::size_t(p)].name);
  j["overview"] = "overview.png";
  j["overview_labels"] = labelsJson(over);
  j["problems"] = nlohmann::json::array();
  for (const Problem& pr : plan.problems) j["problems"].push_back(problemSentence(pr, tree, as));
  // SPEC §3.2: each step's interference with the original meshes, as the Plan panel shows it.
  const std::vector<StepInterference>& interference = doc.plan->interference();
  const double tolerance = doc.plan->meter().tolerance();
  j["tolerance"] = std::isfinite(tolerance) ? nlohmann::json(tolerance) : nlohmann::json("off");
  j["phases"] = nlohmann::json::array();
  for (std::size_t k = 0; k < plan.phases.size(); ++k) {
    ViewRequest v;
    v.view = "phase:" + std::to_string(k);
    v.style = "transparent";  // what moves in colour, the rest faded
    v.output = dir + "/phase_" + std::to_string(k + 1) + ".png";
    v.width = req.width;
    v.height = req.height;
    v.labels = true;
    const RenderReport shot = renderViewToPng(v, doc, viewJson);
    report.files.push_back("phase_" + std::to_string(k + 1) + ".png");
    nlohmann::json ph;
    ph["index"] = k;
    ph["image"] = "phase_" + std::to_string(k + 1) + ".png";
    ph["labels"] = labelsJson(shot);
    ph["steps"] = nlohmann::json::array();
    for (std::size_t s = 0; s < plan.sequence.size(); ++s) {
      const SequenceStep& st = plan.sequence[s];
      if (st.phase != int(k)) continue;
      nlohmann::json step;
      step["step"] = s + 1;
      step["parts"] = nlohmann::json::array();
      for (int p : tree.node(st.partition).parts) step["parts"].push_back(as.parts[std::size_t(p)].name);
      step["action"] = chosenActionJson(st.action, delta, true);
      step["text"] = motionSentence(partitionName(tree, as, st.partition), st.action.path(delta), up);
      const StepInterference x = s < interference.size() ? interference[s] : StepInterference{};
      step.update(stepInterferenceJson(x, tolerance, as));
      // What a technician is told: a step that only the shrunk meshes allow says so.
      if (x.depth > tolerance) step["note"] = "passes only because of shrinking: " + interferenceText(x, as);
      else if (x.depth > 0) step["note"] = "tight: " + interferenceText(x, as) + ", within the tolerance";
      ph["steps"].push_back(step);
      ++report.steps;
    }
    j["phases"].push_back(ph);
  }
  report.solved = plan.solved;
  report.phases = plan.phases.size();

  std::string html = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>Disassembly of " +
                     htmlEscape(std::filesystem::path(doc.path).filename().string()) + "</title><style>" + kStyle +
                     "</style></head><body>\n";
  html += "<h1>Disassembly of " + htmlEscape(std::filesystem::path(doc.path).filename().string()) + "</h1>\n";
  std::vector<std::string> required = j["required"].get<std::vector<std::string>>();
  html += "<p class=\"note\">To reach " + htmlEscape(required.empty() ? std::string("(no part required)") : listText(required)) +
          ": " + std::to_string(report.steps) + " steps in " + std::to_string(report.phases) +
          " phases. Red parts move; see-through parts stay.</p>\n";
  if (!plan.solved) {
    html += "<p class=\"problem\">The plan is not complete:</p><ul>\n";
    for (const auto& p : j["problems"]) html += "<li class=\"problem\">" + htmlEscape(p.get<std::string>()) + "</li>\n";
    html += "</ul>\n";
  }
  html += "<h2>Overview</h2>\n" + figureHtml("overview.png", req.width, req.height, "exploded view");
  for (const auto& ph : j["phases"]) {
    const int n = ph["index"].get<int>() + 1;
    html += "<h2>Phase " + std::to_string(n) + "</h2>\n";
    html += figureHtml(ph["image"].get<std::string>(), req.width, req.height, "phase " + std::to_string(n));
    html += "<ol class=\"steps\">\n";
    for (const auto& st : ph["steps"]) {
      html += "<li value=\"" + std::to_string(st["step"].get<int>()) + "\">" + htmlEscape(st["text"].get<std::string>()) + ".";
      if (st.contains("note"))
        html += std::string(" <span class=\"") + (st["within_tolerance"].get<bool>() ? "note" : "problem") + "\">(" +
                htmlEscape(st["note"].get<std::string>()) + ")</span>";
      html += "</li>\n";
    }
    html += "</ol>\n";
  }
  html += "</body></html>\n";
  store::writeFileAtomically(dir + "/instructions.json", j.dump(2) + "\n");
  store::writeFileAtomically(dir + "/index.html", html);
  report.files.push_back("instructions.json");
  report.files.push_back("index.html");
  return report;
}

}  // namespace dismantle::ui
