#include "ui_test_util.h"

#include <algorithm>
#include <cstdlib>
#include <memory>

#include "engine/core/task.h"
#include "engine/io/load.h"
#include "engine/preprocess/pipeline.h"
#include "engine/session/document.h"

void openPreprocessed(dismantle::Document& doc, const std::string& path, const std::vector<std::string>& fixed) {
  using namespace dismantle;
  doc.path = path;
  doc.assembly = std::make_shared<Assembly>(loadAssembly(doc.path));
  PreprocessParams params;
  params.fixed = fixed;
  RecordingTaskContext ctx;
  doc.info = std::make_shared<StaticInfo>(preprocess(*doc.assembly, params, ctx, ""));
  doc.plan = std::make_unique<PlanSession>(doc.assembly, doc.info);
}

double fractionDifferent(const dismantle::ui::Image& a, const dismantle::ui::Image& b, int tolerance) {
  if (a.width != b.width || a.height != b.height) return 1.0;
  std::size_t different = 0, total = std::size_t(a.width) * a.height;
  for (std::size_t i = 0; i < total; ++i) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.rgba[i * 4 + c]) - int(b.rgba[i * 4 + c])));
    if (d > tolerance) ++different;
  }
  return total ? double(different) / double(total) : 0.0;
}

double fractionRed(const dismantle::ui::Image& image, int x0, int y0, int x1, int y1) {
  std::size_t red = 0, total = 0;
  for (int y = std::max(0, y0); y < std::min(image.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(image.width, x1); ++x) {
      const auto* p = image.pixel(x, y);
      ++total;
      if (p[0] > 120 && p[0] > 2 * p[1] && p[0] > 2 * p[2]) ++red;
    }
  return total ? double(red) / double(total) : 0.0;
}

#include <stb_image.h>

dismantle::ui::Image loadPng(const std::string& path) {
  dismantle::ui::Image image;
  int channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &image.width, &image.height, &channels, 4);
  if (!data) return dismantle::ui::Image{};
  image.rgba.assign(data, data + std::size_t(image.width) * image.height * 4);
  stbi_image_free(data);
  return image;
}
