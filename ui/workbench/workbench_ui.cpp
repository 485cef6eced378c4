// The workbench's chrome: menu bar, docked regions, the 3D viewport with its input, status bar.
#include <glad/gl.h>
// glad before GLFW
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <Eigen/Geometry>
#include <cctype>
#include <cstdio>
#include <filesystem>

#include "engine/core/error.h"
#include "ui/workbench/animation_view.h"
#include "ui/workbench/file_dialog.h"
#include "ui/workbench/key_queue.h"
#include "ui/workbench/shortcuts.h"
#include "ui/workbench/workbench.h"

namespace dismantle::ui {
namespace {

constexpr float kStatusBarHeight = 24.0f;

std::string fileName(const std::string& path) { return std::filesystem::path(path).filename().string(); }

}  // namespace


bool Workbench::runShortcut(const std::string& key) {
  for (const Shortcut& s : shortcuts())
    if (s.name == key) {
      s.action(*this);
      return true;
    }
  return false;
}

bool Workbench::keyboardShortcutSince(const std::string& key, std::uint64_t count) const {
  for (const auto& [serial, name] : recentKeys_)
    if (serial >= count && name == key) return true;
  return false;
}

void Workbench::handleShortcuts() {
  if (!context_.window()) return;
  // Every press since the last frame, even one released before this frame (key_queue.h).
  const std::vector<KeyPress> presses = takeKeyPresses();
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput || fileDialog_->isOpen()) return;  // typing, not commands
  for (const KeyPress& k : presses) {
    if (fileDialog_->isOpen()) break;  // a shortcut just opened it: the rest is typing
    for (const Shortcut& s : shortcuts()) {
      if (s.glfwKey != k.glfwKey || s.ctrl != k.ctrl || s.shift != k.shift || s.alt != k.alt) continue;
      s.action(*this);
      recentKeys_.emplace_back(keyboardShortcuts_++, s.name);
      if (recentKeys_.size() > 32) recentKeys_.pop_front();
      break;
    }
  }
}

void Workbench::drawMenuBar() {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open...", "Ctrl+O")) runShortcut("Ctrl+O");
    if (ImGui::BeginMenu("Open Recent", !settings_.recentFiles.empty())) {
      std::string chosen;
      for (const std::string& r : settings_.recentFiles)
        if (ImGui::MenuItem(r.c_str())) chosen = r;
      if (!chosen.empty()) guardUnsaved("opening another file", [this, chosen] { openFile(chosen); });
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Save Workspace", "Ctrl+S", false, doc_.plan != nullptr)) runShortcut("Ctrl+S");
    if (ImGui::MenuItem("Save Workspace As...", "Ctrl+Shift+S", false, doc_.plan != nullptr))
      runShortcut("Ctrl+Shift+S");
    if (ImGui::MenuItem("Save Screenshot...", nullptr, false, doc_.hasModel()))
      fileDialog_->open(FileDialog::Mode::Save, "Save screenshot", {".png"},
                        [this](const std::string& p) { requestScreenshot(p); });
    // A folder name typed in the path field: index.html, the pictures and the JSON go there.
    if (ImGui::MenuItem("Export Instructions...", nullptr, false, doc_.plan != nullptr))
      fileDialog_->open(FileDialog::Mode::Save, "Export instructions to a folder", {},
                        [this](const std::string& p) { exportInstructions(p); });
    if (ImGui::MenuItem("Close", nullptr, false, doc_.hasModel())) guardUnsaved("closing", [this] { closeDocument(); });
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) requestQuitChecked();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    if (ImGui::MenuItem("Undo", "Ctrl+Z", false, canUndo())) undo();
    if (ImGui::MenuItem("Redo", "Ctrl+Y", false, canRedo())) redo();
    if (ImGui::MenuItem("Fuse Selected Partitions", nullptr, false, selectedPartitions_.size() >= 2))
      fusePartitions(selectedPartitions_);
    ImGui::Separator();
    const bool any = !selection_.empty();
    const bool req = any && doc_.isRequired(selection_.front());
    if (ImGui::MenuItem("Required", "R", req, any)) setRequired(selection_, !req);
    const bool fixed = any && doc_.isFixed(selection_.front());
    if (ImGui::MenuItem("Fixed", nullptr, fixed, any)) setFixed(selection_, !fixed);
    const bool sep = any && doc_.isSeparator(selection_.front());
    if (ImGui::MenuItem("Separator", nullptr, sep, any)) setSeparator(selection_, !sep);
    ImGui::Separator();
    if (ImGui::MenuItem("Clear Selection", "Escape", false, any)) clearSelection();
    if (ImGui::MenuItem("Focus Selected Partition", "Enter", false, editedPartition() >= 0)) focusSelected();
    if (ImGui::MenuItem("Focus Parent", "Backspace", false, focus_ != 0)) focusParent();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Transparent", "T", style_ == RenderStyle::Transparent)) setStyle(RenderStyle::Transparent);
    if (ImGui::MenuItem("Opaque", "O", style_ == RenderStyle::Opaque)) setStyle(RenderStyle::Opaque);
    if (ImGui::MenuItem("Involved", "I", style_ == RenderStyle::Involved)) setStyle(RenderStyle::Involved);
    ImGui::Separator();
    if (ImGui::MenuItem("Contact Graph", "C", showContacts_, doc_.info != nullptr)) toggleContactGraph();
    if (ImGui::MenuItem("Ground", "G", showGround_)) setGround(!showGround_);
    if (ImGui::MenuItem("Animation View", "A", animationOn_, doc_.plan != nullptr)) setAnimation(!animationOn_);
    if (ImGui::MenuItem("Orthographic", "P", camera_.orthographic)) setOrthographic(!camera_.orthographic);
    if (ImGui::MenuItem("Step Labels", "L", showLabels_, doc_.plan != nullptr)) setLabels(!showLabels_);
    if (ImGui::MenuItem("Hide Selected", "H", false, !selection_.empty())) hideParts(selection_);
    if (ImGui::MenuItem("Isolate Selected", "Shift+H", false, !selection_.empty())) isolateParts(selection_);
    if (ImGui::MenuItem("Show All", "Alt+H", false, hiddenCount() > 0)) showAllParts();
    if (ImGui::BeginMenu("Section Plane", doc_.hasModel())) {
      Section s = section_;
      if (ImGui::MenuItem("Off", nullptr, s.axis < 0)) s.axis = -1;
      for (int a = 0; a < 3; ++a) {
        const char* names[3] = {"Across X", "Across Y", "Across Z"};
        if (ImGui::MenuItem(names[a], nullptr, s.axis == a)) s.axis = a;
      }
      float pos = float(s.position);
      ImGui::SetNextItemWidth(160);
      if (ImGui::SliderFloat("##section_position", &pos, 0.0f, 1.0f, "at %.2f of the box")) s.position = pos;
      ImGui::Checkbox("Keep the other side", &s.flip);
      if (s.axis != section_.axis || s.position != section_.position || s.flip != section_.flip) setSection(s);
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Fit All", "F")) fitView(false);
    if (ImGui::MenuItem("Fit Selection", "Shift+F", false, !selection_.empty())) fitView(true);
    if (ImGui::BeginMenu("Camera")) {
      for (const char* k : {"1", "2", "3", "4", "5", "6", "7"})
        for (const Shortcut& s : shortcuts())
          if (s.name == k && ImGui::MenuItem(s.description.c_str(), k)) s.action(*this);
      ImGui::EndMenu();
    }
    ImGui::Separator();
    for (DockEdge e : {DockEdge::Left, DockEdge::Right, DockEdge::Bottom}) {
      DockRegion& r = settings_.layout.region(e);
      const std::string label = std::string("Show ") + edgeName(e) + " panels";
      if (ImGui::MenuItem(label.c_str(), nullptr, !r.hidden)) r.hidden = !r.hidden;
    }
    if (ImGui::BeginMenu("Panels")) {
      for (const auto& p : panels_)
        if (ImGui::MenuItem(p->title().c_str())) showPanel(p->id());
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Reset Layout")) {
      settings_.layout = DockLayout{};
      std::vector<std::pair<std::string, DockEdge>> ids;
      for (const auto& p : panels_) ids.emplace_back(p->id(), p->defaultEdge());
      settings_.layout.reconcile(ids);
    }
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    ImGui::TextDisabled("Shortcuts");
    ImGui::Separator();
    for (const Shortcut& s : shortcuts()) ImGui::MenuItem(s.description.c_str(), s.name.c_str(), false, false);
    ImGui::Separator();
    ImGui::MenuItem("Click: select a part   Ctrl+click: add or remove it", nullptr, false, false);
    ImGui::MenuItem("Left drag: orbit   Right/middle drag: pan   Wheel: zoom", nullptr, false, false);
    ImGui::EndMenu();
  }
  // The document on the right of the menu bar.
  if (doc_.hasModel()) {
    const std::string title = fileName(doc_.path) + (doc_.modified ? "  (modified)" : "");
    ImGui::SameLine(ImGui::GetWindowWidth() - ImGui::CalcTextSize(title.c_str()).x - 16);
    ImGui::TextDisabled("%s", title.c_str());
  }
  ImGui::EndMainMenuBar();
}

void Workbench::drawStatusBar(float y, float height) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(0, y));
  ImGui::SetNextWindowSize(ImVec2(display.x, height));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(10, 4));
  ImGui::PushStyleColor(ImGuiCol_WindowBg, ImGui::GetStyleColorVec4(ImGuiCol_MenuBarBg));
  ImGui::Begin("##status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoBringToFrontOnFocus);
  char right[200];
  if (doc_.hasModel())
    std::snprintf(right, sizeof right, "%d parts%s   %zu triangles   %d selected   %.1f ms", doc_.partCount(),
                  hiddenCount() > 0 ? (" (" + std::to_string(hiddenCount()) + " hidden)").c_str() : "",
                  doc_.assembly->triangleCount(), int(selection_.size()), frameMs_);
  else
    std::snprintf(right, sizeof right, "%.1f ms", frameMs_);
  const float rightWidth = ImGui::CalcTextSize(right).x;
  // The last log line on the left, cut off before the counters on the right (full text: Log panel).
  const ImVec2 at = ImGui::GetCursorScreenPos();
  ImGui::PushClipRect(at, ImVec2(display.x - rightWidth - 28, y + height), true);
  if (busy()) {
    ImGui::Text("%s", tasks_.line().c_str());
  } else if (const std::string hint = statusHint(); !hint.empty()) {
    ImGui::TextColored(ImVec4(0.55f, 0.85f, 1, 1), "%s", hint.c_str());
  } else if (!log_.empty()) {
    const LogEntry& e = log_.back();
    const ImVec4 colour = e.level == LogEntry::Level::Error     ? ImVec4(1, 0.45f, 0.4f, 1)
                          : e.level == LogEntry::Level::Warning ? ImVec4(1, 0.8f, 0.35f, 1)
                                                                : ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled);
    ImGui::TextColored(colour, "%s", e.text.c_str());
  }
  ImGui::PopClipRect();
  ImGui::SameLine(display.x - rightWidth - 12);
  ImGui::TextDisabled("%s", right);
  ImGui::End();
  ImGui::PopStyleColor();
  ImGui::PopStyleVar();
}

void Workbench::drawUi() {
  drawMenuBar();
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float top = ImGui::GetFrameHeight();
  Rect area{0, top, display.x, display.y - top - kStatusBarHeight};
  const Rect viewport = drawDockLayout(
      settings_.layout, area,
      [this](const std::string& id) {
        for (const auto& p : panels_)
          if (id == p->id()) return p->title();
        return id;
      },
      [this](const std::string& id) {
        for (const auto& p : panels_)
          if (id == p->id()) {
            p->draw(*this);
            drawingPanels_.push_back(id);
          }
      });
  drawnPanels_.swap(drawingPanels_);
  drawingPanels_.clear();
  drawViewport(viewport);
  drawStatusBar(display.y - kStatusBarHeight, kStatusBarHeight);
  fileDialog_->draw();
}

void Workbench::drawViewport(const Rect& r) {
  viewportRect_ = r;
  ImGui::SetNextWindowPos(ImVec2(r.x, r.y));
  ImGui::SetNextWindowSize(ImVec2(r.w, r.h));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::Begin("##viewport", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoScrollWithMouse);
  // The animation view's snapshot strip takes the bottom of the viewport, under the 3D view.
  const float strip = animationOn_ ? std::min(kAnimationStripHeight, r.h * 0.5f) : 0.0f;
  const int w = std::max(1, int(r.w)), h = std::max(1, int(r.h - strip));
  if (fitPending_ && doc_.hasModel()) {
    fitView(false);
    fitPending_ = false;
  }
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  // Input first, so this frame already shows its effect.
  ImGui::InvisibleButton(
      "##view", ImVec2(float(w), float(h)),
      ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight | ImGuiButtonFlags_MouseButtonMiddle);
  const ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsItemActive()) {
    const ImVec2 d = io.MouseDelta;
    if (ImGui::IsMouseDown(ImGuiMouseButton_Right) || ImGui::IsMouseDown(ImGuiMouseButton_Middle) ||
        (ImGui::IsMouseDown(ImGuiMouseButton_Left) && io.KeyShift))
      camera_.pan(d.x, d.y, float(h));
    else if (ImGui::IsMouseDown(ImGuiMouseButton_Left))
      camera_.orbit(d.x, d.y);
  }
  if (ImGui::IsItemHovered() && io.MouseWheel != 0) camera_.zoom(io.MouseWheel);
  // A click is a press and release of the left button that did not drag (a drag orbits): CAD
  // tools select on click. It is judged at the release, when the drag distance is known.
  const float threshold = io.MouseDragThreshold;
  if (ImGui::IsItemDeactivated() && ImGui::IsMouseReleased(ImGuiMouseButton_Left) &&
      io.MouseDragMaxDistanceSqr[ImGuiMouseButton_Left] <= threshold * threshold && doc_.hasModel())
    handleViewClick(int(io.MousePos.x - origin.x), int(io.MousePos.y - origin.y), w, h);
  // The blur waits for the camera to rest (fluid orbiting on llvmpipe), except in screenshots.
  scene_->setBlurOnlyAtRest(screenshotRequests_.empty());
  scene_->render(camera_, w, h);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddImage(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(scene_->target().colorTexture())), origin,
               ImVec2(origin.x + w, origin.y + h), ImVec2(0, 1), ImVec2(1, 0));

  // Overlays drawn by ImGui on top of the 3D view: title, style, axes, empty state.
  const ImU32 dim = IM_COL32(200, 205, 212, 200);
  if (doc_.hasModel()) {
    std::string focusLine;  // the focus path (§4.2.2), when inside a partition
    if (focus_ != 0)
      for (int x : focusPath()) focusLine += (focusLine.empty() ? "    focus: P" : " > P") + std::to_string(x);
    char line[300];
    std::snprintf(line, sizeof line, "%s    %s%s", fileName(doc_.path).c_str(), styleName(style_), focusLine.c_str());
    dl->AddText(ImVec2(origin.x + 12, origin.y + 10), dim, line);
    // Axis triad, bottom left.
    const ImVec2 c(origin.x + 42, origin.y + h - 42);
    const Eigen::Matrix4f view = camera_.view();
    const char* names[3] = {"X", "Y", "Z"};
    const ImU32 colours[3] = {IM_COL32(230, 80, 70, 255), IM_COL32(110, 200, 90, 255), IM_COL32(80, 140, 240, 255)};
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3f axis = view.block<3, 3>(0, 0) * Eigen::Vector3f::Unit(i);
      const ImVec2 tip(c.x + axis.x() * 26, c.y - axis.y() * 26);
      dl->AddLine(c, tip, colours[i], 2.0f);
      dl->AddText(ImVec2(tip.x - 4, tip.y - 8), colours[i], names[i]);
    }
  } else if (!busy()) {
    const char* hint = "Open a model with Ctrl+O, or drop a file here";
    const ImVec2 size = ImGui::CalcTextSize(hint);
    dl->AddText(ImVec2(origin.x + (w - size.x) / 2, origin.y + (h - size.y) / 2), dim, hint);
  }
  drawLabels(Rect{origin.x, origin.y, float(w), float(h)});
  if (animationOn_) {
    drawAnimationOverlay(Rect{origin.x, origin.y, float(w), float(h)});
    drawAnimationStrip(Rect{origin.x, origin.y + float(h), float(w), strip});
  }
  if (busy()) {
    const std::string text = tasks_.line();
    const ImVec2 size = ImGui::CalcTextSize(text.c_str());
    const ImVec2 p(origin.x + (w - size.x) / 2, origin.y + h - 60);
    dl->AddRectFilled(ImVec2(p.x - 14, p.y - 8), ImVec2(p.x + size.x + 14, p.y + size.y + 8), IM_COL32(20, 22, 26, 210),
                      4);
    dl->AddText(p, IM_COL32(235, 238, 242, 255), text.c_str());
  }
  ImGui::End();
  ImGui::PopStyleVar();
}

void Workbench::handleViewClick(int x, int y, int w, int h) {
  // §4.2.2: selection through the ID buffer. Ctrl (or, as before, Ctrl+Shift) adds or removes the
  // part; a click on the background clears the selection unless Ctrl is held.
  const ImGuiIO& io = ImGui::GetIO();
  const bool additive = io.KeyCtrl;
  const auto hit = scene_->pick(camera_, w, h, x, y);
  if (hit)
    selectPart(*hit, additive);
  else if (!additive)
    clearSelection();
}

std::string Workbench::panelId(const std::string& name) const {
  const auto lower = [](std::string t) {
    for (char& ch : t) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return t;
  };
  std::string known;
  for (const auto& p : panels_) {
    if (lower(name) == lower(p->id()) || lower(name) == lower(p->title())) return p->id();
    known += (known.empty() ? "" : ", ") + p->title();
  }
  throw Error("no panel '" + name + "' (panels: " + known + ")");
}

}  // namespace dismantle::ui
