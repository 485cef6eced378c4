#include "temp_file_util.h"

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace dismantle::test {

std::string writeTempFile(const std::string& folder, const std::string& name, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / (folder + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

}  // namespace dismantle::test
