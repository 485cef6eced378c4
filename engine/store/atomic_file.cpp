#include "engine/store/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "engine/core/error.h"

namespace dismantle::store {
namespace {

std::string lastError() { return std::strerror(errno); }

// Closes and removes the temporary file unless released.
struct TempFile {
  std::string path;
  int fd = -1;
  bool keep = false;
  ~TempFile() {
    if (fd >= 0) ::close(fd);
    if (!keep && !path.empty()) ::unlink(path.c_str());
  }
};

}  // namespace

void writeFileAtomically(const std::string& path, std::string_view bytes) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::random_device rd;
  TempFile tmp;
  for (int attempt = 0; attempt < 16 && tmp.fd < 0; ++attempt) {
    tmp.path = (dir / ("." + target.filename().string() + ".tmp" + std::to_string(rd()))).string();
    tmp.fd = ::open(tmp.path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (tmp.fd < 0 && errno != EEXIST) {
      const std::string why = lastError();
      tmp.path.clear();  // nothing was created
      throw Error(path + ": cannot create a file in " + dir.string() + ": " + why);
    }
  }
  if (tmp.fd < 0) {
    tmp.path.clear();
    throw Error(path + ": cannot create a temporary file next to it");
  }
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t n = ::write(tmp.fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw Error(path + ": write failed: " + lastError());
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(tmp.fd) != 0) throw Error(path + ": fsync failed: " + lastError());
  const int fd = tmp.fd;
  tmp.fd = -1;
  if (::close(fd) != 0) throw Error(path + ": close failed: " + lastError());
  if (::rename(tmp.path.c_str(), path.c_str()) != 0) throw Error(path + ": cannot replace the file: " + lastError());
  tmp.keep = true;  // it is the target now
  if (int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); dfd >= 0) {
    ::fsync(dfd);  // best effort: some file systems do not support syncing directories
    ::close(dfd);
  }
}

std::string readWholeFile(const std::string& path, std::size_t maxBytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, std::string("cannot open: ") + lastError());
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw InputError(path, "cannot determine the file size");
  if (static_cast<std::uint64_t>(size) > maxBytes)
    throw InputError(path, "file too large (" + std::to_string(size) + " bytes)");
  in.seekg(0, std::ios::beg);
  std::string bytes(static_cast<std::size_t>(size), '\0');
  if (size > 0 && !in.read(bytes.data(), size)) throw InputError(path, "read error");
  return bytes;
}

}  // namespace dismantle::store
