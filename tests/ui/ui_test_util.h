#pragma once
// Image helpers shared by the UI tests: where outputs go, and tolerant pixel comparisons.
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "ui/render/render_target.h"

inline std::string testOutput(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "dismantle_ui_tests";
  fs::create_directories(dir);
  return (dir / name).string();
}

// Fraction of pixels whose max channel difference exceeds tolerance.
double fractionDifferent(const dismantle::ui::Image& a, const dismantle::ui::Image& b, int tolerance);

// Fraction of pixels in the rectangle that are "red" (r high, g and b low) — required parts.
double fractionRed(const dismantle::ui::Image& image, int x0, int y0, int x1, int y1);

// Decodes a PNG file (stb_image); an empty image when it cannot be read.
dismantle::ui::Image loadPng(const std::string& path);

namespace dismantle {
struct Document;
}
// Opens the model into `doc`, preprocesses it here with these parts fixed and gives it a planner:
// a document as `render` and `instructions` draw it.
void openPreprocessed(dismantle::Document& doc, const std::string& path, const std::vector<std::string>& fixed);

#include <fstream>
inline void writeFileForTest(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}
