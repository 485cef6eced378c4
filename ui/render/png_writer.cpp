#include "ui/render/png_writer.h"

#include <stb_image_write.h>

#include <filesystem>
#include <system_error>

#include "engine/core/error.h"

namespace dismantle::ui {

void writePng(const std::string& path, const Image& image) {
  namespace fs = std::filesystem;
  if (image.width <= 0 || image.height <= 0) throw Error(path + ": nothing to save (empty image)");
  const std::string temp = path + ".tmp";
  if (!stbi_write_png(temp.c_str(), image.width, image.height, 4, image.rgba.data(), image.width * 4)) {
    std::error_code ignore;
    fs::remove(temp, ignore);
    throw Error(path + ": cannot write PNG (is the folder there and writable?)");
  }
  std::error_code ec;
  fs::rename(temp, path, ec);
  if (ec) {
    fs::remove(temp, ec);
    throw Error(path + ": cannot write PNG: " + ec.message());
  }
}

}  // namespace dismantle::ui
