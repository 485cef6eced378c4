#include "fuzz_input.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <new>

#include "engine/core/error.h"

namespace dismantle::fuzz {

std::string inputFile(const std::uint8_t* data, std::size_t size, std::string_view extension) {
  static const std::string dir = std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path().string();
  const std::string path = dir + "/dismantle_fuzz_" + std::to_string(::getpid()) + std::string(extension);
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

void expectCleanRefusal(const std::function<void()>& read) {
  try {
    read();
  } catch (const Error&) {
    // the reader refused the input with a message: what it should do
  } catch (const std::exception& e) {
    std::fprintf(stderr, "reader let a %s escape: %s\n", typeid(e).name(), e.what());
    std::abort();
  }
}

}  // namespace dismantle::fuzz

// Allocation as a production build sees it, within the targets' memory. Coin allocates a binary
// file's value counts as read (SoMField::allocValues(-1879048192)): without sanitizers that throws
// std::bad_alloc, which the reader turns into an InputError; ASan's operator new aborts instead,
// so every such input would be a finding the shipped program does not have. Beyond 1 GiB these
// throw, as an operator new out of memory would (a count of a few hundred million is still
// allocated and filled by Coin before it fails: slow, and a memory spike the workbench's child
// reader bounds, not this); below, malloc (which ASan checks) does the work.
namespace {
constexpr std::size_t kLargest = std::size_t{1} << 30;
void* allocate(std::size_t size) {
  void* p = size <= kLargest ? std::malloc(size ? size : 1) : nullptr;
  if (!p) throw std::bad_alloc();
  return p;
}
}  // namespace
void* operator new(std::size_t size) { return allocate(size); }
void* operator new[](std::size_t size) { return allocate(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return size <= kLargest ? std::malloc(size ? size : 1) : nullptr; }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return size <= kLargest ? std::malloc(size ? size : 1) : nullptr; }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
