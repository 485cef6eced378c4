#include "engine/io/obj_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "engine/core/error.h"
#include "engine/io/file_bytes.h"

namespace dismantle {
namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && isSpace(s.back())) s.remove_suffix(1);
  return s;
}

// Splits off the first whitespace-separated token of `s`.
std::string_view nextToken(std::string_view& s) {
  while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
  std::size_t n = 0;
  while (n < s.size() && !isSpace(s[n])) ++n;
  std::string_view token = s.substr(0, n);
  s.remove_prefix(n);
  return token;
}

// Iterates logical lines: a line ending in '\' continues on the next one (OBJ spec).
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    number_ = nextNumber_;
    joined_.clear();
    bool continued = false;
    for (;;) {
      std::size_t end = text_.find('\n', pos_);
      if (end == std::string_view::npos) end = text_.size();
      std::string_view piece = text_.substr(pos_, end - pos_);
      pos_ = end + 1;
      ++nextNumber_;
      std::string_view body = trim(piece);
      if (!body.empty() && body.back() == '\\' && pos_ < text_.size()) {
        joined_.append(body.substr(0, body.size() - 1));
        joined_.push_back(' ');
        continued = true;
        continue;
      }
      if (continued) {
        joined_.append(piece);
        line = joined_;
      } else {
        line = piece;
      }
      return true;
    }
  }
  std::size_t number() const { return number_; }  // 1-based number of the line's first row

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t number_ = 0, nextNumber_ = 1;
  std::string joined_;
};

bool isIgnoredKeyword(std::string_view k) {
  static constexpr std::string_view known[] = {"vp",     "usemtl", "mtllib", "s",      "mg",   "lod",
                                               "maplib", "usemap", "shadow_obj", "trace_obj", "bevel",
                                               "c_interp", "d_interp", "ctech", "stech", "call", "csh"};
  return std::find(std::begin(known), std::end(known), k) != std::end(known);
}

bool isFreeFormKeyword(std::string_view k) {
  static constexpr std::string_view known[] = {"cstype", "deg", "bmat", "step", "curv", "curv2", "surf",
                                               "parm",   "trim", "hole", "scrv", "sp",  "end",   "con"};
  return std::find(std::begin(known), std::end(known), k) != std::end(known);
}

struct Counts {
  std::size_t v = 0, vt = 0, vn = 0, f = 0, o = 0, g = 0;
};

// First pass: statement counts, so limits are enforced and memory reserved before parsing.
Counts countStatements(std::string_view text) {
  Counts c;
  LineReader lines(text);
  std::string_view line;
  while (lines.next(line)) {
    std::string_view rest = line;
    std::string_view k = nextToken(rest);
    if (k == "v") ++c.v;
    else if (k == "vt") ++c.vt;
    else if (k == "vn") ++c.vn;
    else if (k == "f" || k == "fo") ++c.f;
    else if (k == "o") ++c.o;
    else if (k == "g") ++c.g;
  }
  return c;
}

class ObjParser {
 public:
  ObjParser(std::string_view text, const std::string& file, const LoadOptions& options)
      : text_(text), file_(file), options_(options) {}

  std::vector<RawPart> parse(std::vector<std::string>* warnings) {
    counts_ = countStatements(text_);
    if (counts_.f > options_.maxTriangles)
      fail(0, std::to_string(counts_.f) + " faces exceed the limit of " + std::to_string(options_.maxTriangles) +
                  " triangles");
    partsFromO_ = counts_.o > 0;
    const std::size_t partStatements = partsFromO_ ? counts_.o : counts_.g;
    if (partStatements > options_.maxParts)
      fail(0, std::to_string(partStatements) + " parts exceed the limit of " + std::to_string(options_.maxParts));
    if (counts_.v > std::numeric_limits<std::uint32_t>::max() - 1) fail(0, "too many vertices");
    positions_.reserve(counts_.v);

    LineReader lines(text_);
    std::string_view line;
    while (lines.next(line)) {
      line_ = lines.number();
      std::string_view rest = line;
      std::string_view k = nextToken(rest);
      if (k.empty() || k.front() == '#') continue;
      if (k == "v") {
        readVertex(rest);
      } else if (k == "f" || k == "fo") {
        readFace(rest);
      } else if (k == "o") {
        startPart(trim(rest));
      } else if (k == "g") {
        if (!partsFromO_) startPart(trim(rest));
      } else if (k == "vt") {
        ++vtSeen_;
      } else if (k == "vn") {
        ++vnSeen_;
      } else if (k == "l" || k == "p") {
        ++linesAndPoints_;
      } else if (isFreeFormKeyword(k)) {
        ++freeForm_;
      } else if (!isIgnoredKeyword(k)) {
        if (unknown_++ == 0) firstUnknown_ = "line " + std::to_string(line_) + ": unknown statement '" +
                                             std::string(k.substr(0, 40)) + "'";
        continue;
      }
      ++known_;
    }
    if (unknown_ > known_) fail(0, "does not look like an OBJ file (" + firstUnknown_ + ")");
    if (warnings) {
      if (unknown_) warnings->push_back(std::to_string(unknown_) + " unknown statement(s) ignored, first at " + firstUnknown_);
      if (linesAndPoints_) warnings->push_back(std::to_string(linesAndPoints_) + " line/point element(s) ignored");
      if (freeForm_) warnings->push_back(std::to_string(freeForm_) + " free-form geometry statement(s) ignored");
    }
    if (totalTriangles_ == 0) fail(0, "no faces found");
    return finish();
  }

 private:
  struct PendingPart {
    std::string name;
    std::vector<std::uint32_t> corners;  // global vertex indices, 3 per triangle
  };

  [[noreturn]] void fail(std::size_t line, const std::string& problem) const {
    throw InputError(file_, line ? "line " + std::to_string(line) + ": " + problem : problem);
  }

  double number(std::string_view token) const {
    if (!token.empty() && token.front() == '+') token.remove_prefix(1);
    double value = 0;
    auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || end != token.data() + token.size())
      fail(line_, "'" + std::string(token.substr(0, 40)) + "' is not a number");
    return value;
  }

  // Significant digits of a decimal token with a fraction or exponent (0 for plain integers,
  // which are exact): tells the precision the writer kept.
  static int significantDigits(std::string_view t) {
    const std::size_t e = t.find_first_of("eE");
    std::string_view mantissa = t.substr(0, e);
    if (e == std::string_view::npos && mantissa.find('.') == std::string_view::npos) return 0;
    int digits = 0;
    bool leading = true;
    for (char ch : mantissa) {
      if (ch < '0' || ch > '9') continue;
      if (leading && ch == '0') continue;
      leading = false;
      ++digits;
    }
    return digits;
  }

  void readVertex(std::string_view rest) {
    double xyz[3];
    for (double& c : xyz) {
      std::string_view t = nextToken(rest);
      if (t.empty()) fail(line_, "a vertex needs 3 coordinates");
      maxDigits_ = std::max(maxDigits_, significantDigits(t));
      c = number(t);
      if (!std::isfinite(c)) fail(line_, "vertex has a non-finite coordinate (" + std::string(t) + ")");
    }
    // Up to four more numbers (w, or r g b vertex colours) are allowed and ignored.
    for (int extra = 0; !trim(rest).empty(); ++extra) {
      std::string_view t = nextToken(rest);
      if (t.front() == '#') break;
      if (extra == 4) fail(line_, "a vertex has at most 7 numbers");
      number(t);
    }
    positions_.emplace_back(xyz[0], xyz[1], xyz[2]);
  }

  // Resolves one OBJ index (1-based, or negative = relative to the elements read so far).
  std::size_t resolve(std::string_view token, std::size_t seen, std::size_t total, const char* what) const {
    long long i = 0;
    auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), i);
    if (ec != std::errc() || end != token.data() + token.size())
      fail(line_, "'" + std::string(token.substr(0, 40)) + "' is not a " + what + " index");
    if (i == 0) fail(line_, std::string(what) + " index 0 is invalid (OBJ indices start at 1)");
    if (i < 0) {
      if (static_cast<unsigned long long>(-i) > seen)
        fail(line_, std::string(what) + " index " + std::to_string(i) + " refers before the first " + what);
      return seen - static_cast<std::size_t>(-i);
    }
    if (static_cast<unsigned long long>(i) > total)
      fail(line_, std::string(what) + " index " + std::to_string(i) + " is out of range (the file has " +
                      std::to_string(total) + ")");
    return static_cast<std::size_t>(i - 1);
  }

  void readFace(std::string_view rest) {
    corners_.clear();
    for (std::string_view t = nextToken(rest); !t.empty(); t = nextToken(rest)) {
      if (t.front() == '#') break;
      // v, v/vt, v//vn, v/vt/vn
      const std::size_t s1 = t.find('/');
      corners_.push_back(static_cast<std::uint32_t>(resolve(t.substr(0, s1), positions_.size(), counts_.v, "vertex")));
      if (s1 == std::string_view::npos) continue;
      std::string_view tail = t.substr(s1 + 1);
      const std::size_t s2 = tail.find('/');
      std::string_view vt = tail.substr(0, s2);
      if (!vt.empty()) resolve(vt, vtSeen_, counts_.vt, "texture coordinate");
      if (s2 != std::string_view::npos) {
        std::string_view vn = tail.substr(s2 + 1);
        if (vn.empty() || vn.find('/') != std::string_view::npos) fail(line_, "malformed face corner '" + std::string(t) + "'");
        resolve(vn, vnSeen_, counts_.vn, "normal");
      }
    }
    if (corners_.size() < 3) fail(line_, "a face needs at least 3 vertices");
    totalTriangles_ += corners_.size() - 2;
    if (totalTriangles_ > options_.maxTriangles)
      fail(line_, "more than " + std::to_string(options_.maxTriangles) + " triangles (the limit)");
    if (parts_.empty()) parts_.push_back({fileStem(file_), {}});
    auto& out = parts_.back().corners;
    for (std::size_t k = 1; k + 1 < corners_.size(); ++k) {  // fan triangulation
      out.push_back(corners_[0]);
      out.push_back(corners_[k]);
      out.push_back(corners_[k + 1]);
    }
  }

  void startPart(std::string_view name) {
    // A part statement with no faces since the last one is just a rename.
    if (!parts_.empty() && parts_.back().corners.empty()) parts_.pop_back();
    parts_.push_back({std::string(name), {}});
  }

  std::vector<RawPart> finish() {
    // d significant digits: each coordinate within half a unit of its last digit.
    const double precision = maxDigits_ > 0 ? 0.5 * std::pow(10.0, 1 - std::min(maxDigits_, 17)) : 0.0;
    std::vector<RawPart> out;
    std::vector<std::uint32_t> localOf(positions_.size(), 0), stamp(positions_.size(), 0);
    std::uint32_t id = 0;
    for (PendingPart& pp : parts_) {
      if (pp.corners.empty()) continue;
      ++id;
      RawPart rp;
      rp.name = std::move(pp.name);
      rp.precision = precision;
      rp.mesh.triangles.reserve(pp.corners.size() / 3);
      for (std::size_t c = 0; c < pp.corners.size(); c += 3) {
        Tri t{};
        for (int k = 0; k < 3; ++k) {
          const std::uint32_t g = pp.corners[c + k];
          if (stamp[g] != id) {
            stamp[g] = id;
            localOf[g] = static_cast<std::uint32_t>(rp.mesh.vertices.size());
            rp.mesh.vertices.push_back(positions_[g]);
          }
          t[k] = localOf[g];
        }
        rp.mesh.triangles.push_back(t);
      }
      std::vector<std::uint32_t>().swap(pp.corners);
      out.push_back(std::move(rp));
    }
    return out;
  }

  std::string_view text_;
  const std::string& file_;
  const LoadOptions& options_;
  Counts counts_;
  bool partsFromO_ = false;
  std::size_t line_ = 0;
  std::vector<Vec3> positions_;
  std::size_t vtSeen_ = 0, vnSeen_ = 0;
  std::vector<PendingPart> parts_;
  std::vector<std::uint32_t> corners_;
  std::size_t totalTriangles_ = 0;
  int maxDigits_ = 0;
  std::size_t known_ = 0, unknown_ = 0, linesAndPoints_ = 0, freeForm_ = 0;
  std::string firstUnknown_;
};

}  // namespace

std::vector<RawPart> parseObj(std::string_view text, const std::string& file, const LoadOptions& options,
                              std::vector<std::string>* warnings) {
  return ObjParser(text, file, options).parse(warnings);
}

std::vector<RawPart> readObjParts(const std::string& path, const LoadOptions& options,
                                  std::vector<std::string>* warnings) {
  const std::string bytes = readFileBytes(path, options);
  if (!looksLikeText(bytes)) throw InputError(path, "not a text file, so not an OBJ file (binary content)");
  return parseObj(bytes, path, options, warnings);
}

}  // namespace dismantle
