#pragma once
// Byte-level encoding for the static-information file: LEB128 varints (zigzag for signed),
// doubles as their exact 64-bit patterns (little-endian, so a round trip is bit-identical) and
// length-prefixed strings. The reader checks every read against the bytes left and throws
// InputError(file, ...) instead of reading past the end or allocating absurd amounts. The reader
// process's result (engine/io/raw_assembly_codec.h) is read with it too, under its own message.
#include <bit>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/error.h"

namespace dismantle::store {

class ByteWriter {
 public:
  void u8(std::uint8_t v) { bytes_.push_back(static_cast<char>(v)); }
  void fixed32(std::uint32_t v) {
    for (int k = 0; k < 4; ++k) u8(static_cast<std::uint8_t>(v >> (8 * k)));
  }
  void fixed64(std::uint64_t v) {
    for (int k = 0; k < 8; ++k) u8(static_cast<std::uint8_t>(v >> (8 * k)));
  }
  void varint(std::uint64_t v) {
    while (v >= 0x80) {
      u8(static_cast<std::uint8_t>(v | 0x80));
      v >>= 7;
    }
    u8(static_cast<std::uint8_t>(v));
  }
  void svarint(std::int64_t v) {  // zigzag: small magnitudes of either sign stay short
    varint((static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63));
  }
  void f64(double v) { fixed64(std::bit_cast<std::uint64_t>(v)); }
  void str(std::string_view s) {
    varint(s.size());
    bytes_.append(s);
  }
  void raw(std::string_view s) { bytes_.append(s); }
  const std::string& bytes() const { return bytes_; }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

class ByteReader {
 public:
  // `problem` starts every failure's message (what kind of bytes these were meant to be).
  ByteReader(std::string_view bytes, std::string file, std::string problem = "corrupt static-information file: ")
      : data_(bytes), file_(std::move(file)), problem_(std::move(problem)) {}

  std::size_t left() const { return data_.size() - pos_; }
  bool atEnd() const { return pos_ == data_.size(); }

  std::uint8_t u8(const char* what) {
    need(1, what);
    return static_cast<std::uint8_t>(data_[pos_++]);
  }
  std::uint32_t fixed32(const char* what) {
    need(4, what);
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v |= std::uint32_t{static_cast<std::uint8_t>(data_[pos_++])} << (8 * k);
    return v;
  }
  std::uint64_t fixed64(const char* what) {
    need(8, what);
    std::uint64_t v = 0;
    for (int k = 0; k < 8; ++k) v |= std::uint64_t{static_cast<std::uint8_t>(data_[pos_++])} << (8 * k);
    return v;
  }
  std::uint64_t varint(const char* what) {
    std::uint64_t v = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      const std::uint8_t b = u8(what);
      if (shift == 63 && b > 1) fail(std::string("overlong number in ") + what);
      v |= std::uint64_t{b & 0x7fu} << shift;
      if (!(b & 0x80)) return v;
    }
    fail(std::string("overlong number in ") + what);
  }
  std::int64_t svarint(const char* what) {
    const std::uint64_t z = varint(what);
    return static_cast<std::int64_t>(z >> 1) ^ -static_cast<std::int64_t>(z & 1);
  }
  // A signed integer that must lie in [lo, hi].
  int integer(const char* what, std::int64_t lo, std::int64_t hi) {
    const std::int64_t v = svarint(what);
    if (v < lo || v > hi) fail(std::string(what) + " out of range (" + std::to_string(v) + ")");
    return static_cast<int>(v);
  }
  double f64(const char* what) { return std::bit_cast<double>(fixed64(what)); }
  std::string str(const char* what) {
    const std::size_t n = count(what, 1);
    std::string s(data_.substr(pos_, n));
    pos_ += n;
    return s;
  }
  // The next n bytes as they are (bulk arrays); n must be there.
  std::string_view bytes(std::size_t n, const char* what) {
    need(n, what);
    const std::string_view s = data_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  // An element count, refused unless that many elements of at least minBytes each could still
  // follow: a corrupt length can never make us allocate more than the file could describe.
  std::size_t count(const char* what, std::size_t minBytes) {
    const std::uint64_t n = varint(what);
    if (minBytes > 0 && n > left() / minBytes)
      fail(std::string("length of ") + what + " (" + std::to_string(n) + ") exceeds the file");
    return static_cast<std::size_t>(n);
  }
  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(file_, problem_ + problem + " at byte " + std::to_string(pos_));
  }

 private:
  void need(std::size_t n, const char* what) {
    if (left() < n) fail(std::string("truncated while reading ") + what);
  }
  std::string_view data_;
  std::size_t pos_ = 0;
  std::string file_;
  std::string problem_;
};

}  // namespace dismantle::store
