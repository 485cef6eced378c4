#include "engine/io/file_bytes.h"

#include <filesystem>
#include <fstream>

#include "engine/core/error.h"

namespace dismantle {

std::size_t checkInputFile(const std::string& path, const LoadOptions& options) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "no such file");
  if (fs::is_directory(path, ec)) throw InputError(path, "is a directory, not a model file");
  const auto size = fs::file_size(path, ec);
  if (ec) throw InputError(path, "cannot read the file size: " + ec.message());
  if (size == 0) throw InputError(path, "file is empty");
  if (size > options.maxFileBytes)
    throw InputError(path, "file has " + std::to_string(size) + " bytes, more than the limit of " +
                               std::to_string(options.maxFileBytes));
  return static_cast<std::size_t>(size);
}

std::string readFileBytes(const std::string& path, const LoadOptions& options) {
  const std::size_t size = checkInputFile(path, options);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the file for reading");
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::size_t>(in.gcount()) != size) throw InputError(path, "could not read the whole file");
  return bytes;
}

bool looksLikeText(const std::string& bytes, std::size_t probe) {
  const std::size_t n = std::min(bytes.size(), probe);
  std::size_t control = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(bytes[i]);
    if (c == 0) return false;
    if (c < 32 && c != '\n' && c != '\r' && c != '\t' && c != '\f' && c != '\v') ++control;
  }
  return control * 100 <= n;  // at most 1% odd control bytes
}

std::string fileStem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

}  // namespace dismantle
