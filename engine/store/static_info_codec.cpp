// Payload encoding of the static-information file (layout in static_info_file.h). Sparse by
// construction: only positive blocking relations, part indices as gaps, secondary stop sets as
// inclusive runs, action directions as references into the part's direction list.
#include <limits>

#include "engine/store/byte_codec.h"
#include "engine/store/content_hash.h"
#include "engine/store/static_info_file.h"

namespace dismantle {
namespace {

using store::ByteReader;
using store::ByteWriter;

constexpr std::int64_t kIntMax = std::numeric_limits<int>::max();
constexpr std::int64_t kIntMin = std::numeric_limits<int>::min();

void putVec(ByteWriter& w, const Vec3& v) {
  for (int a = 0; a < 3; ++a) w.f64(v[a]);
}
Vec3 getVec(ByteReader& r, const char* what) {
  Vec3 v;
  for (int a = 0; a < 3; ++a) v[a] = r.f64(what);
  return v;
}

bool sameBits(const Vec3& a, const Vec3& b) {
  for (int k = 0; k < 3; ++k)
    if (std::bit_cast<std::uint64_t>(a[k]) != std::bit_cast<std::uint64_t>(b[k])) return false;
  return true;
}

// An action direction: k + 1 when it is bit-identical to directions[k], else 0 and the vector.
void putDirection(ByteWriter& w, const Vec3& v, const std::vector<Vec3>& directions) {
  for (std::size_t k = 0; k < directions.size(); ++k)
    if (sameBits(v, directions[k])) {
      w.varint(k + 1);
      return;
    }
  w.varint(0);
  putVec(w, v);
}
Vec3 getDirection(ByteReader& r, const std::vector<Vec3>& directions) {
  const std::uint64_t tag = r.varint("action direction");
  if (tag == 0) return getVec(r, "action direction");
  if (tag > directions.size()) r.fail("action direction refers to a missing direction");
  return directions[tag - 1];
}

// Strictly ascending part indices as gaps (first one as is).
struct PartGaps {
  int previous = -1;
  void put(ByteWriter& w, int part) {
    w.varint(static_cast<std::uint64_t>(part - previous - 1));
    previous = part;
  }
  int get(ByteReader& r, int partCount, const char* what) {
    const std::uint64_t gap = r.varint(what);
    if (gap >= static_cast<std::uint64_t>(partCount - previous - 1)) r.fail(std::string(what) + " part index out of range");
    previous += static_cast<int>(gap) + 1;
    return previous;
  }
};

void putPairs(ByteWriter& w, const std::vector<std::pair<int, int>>& pairs) {
  w.varint(pairs.size());
  int previousI = 0;
  for (const auto& [i, j] : pairs) {
    w.varint(static_cast<std::uint64_t>(i - previousI));
    w.varint(static_cast<std::uint64_t>(j - i - 1));
    previousI = i;
  }
}
std::vector<std::pair<int, int>> getPairs(ByteReader& r, int partCount, const char* what) {
  std::vector<std::pair<int, int>> pairs(r.count(what, 2));
  std::int64_t previousI = 0;
  for (auto& [i, j] : pairs) {
    const std::int64_t ii = previousI + static_cast<std::int64_t>(std::min<std::uint64_t>(r.varint(what), kIntMax));
    const std::int64_t jj = ii + 1 + static_cast<std::int64_t>(std::min<std::uint64_t>(r.varint(what), kIntMax));
    if (jj >= partCount) r.fail(std::string(what) + " part index out of range");
    i = static_cast<int>(ii);
    j = static_cast<int>(jj);
    previousI = ii;
  }
  return pairs;
}

void putStrings(ByteWriter& w, const std::vector<std::string>& v) {
  w.varint(v.size());
  for (const std::string& s : v) w.str(s);
}
std::vector<std::string> getStrings(ByteReader& r, const char* what) {
  std::vector<std::string> v(r.count(what, 1));
  for (std::string& s : v) s = r.str(what);
  return v;
}

void putParams(ByteWriter& w, const PreprocessParams& p) {
  w.f64(p.sigma);
  w.svarint(p.lambda);
  w.f64(p.crackTolerance);
  w.f64(p.tolerance);
  w.f64(p.fovDeg);
  w.svarint(p.res);
  w.f64(p.contactD);
  w.svarint(p.stops);
  putStrings(w, p.fixed);
  putStrings(w, p.separators);
  w.varint(p.extraDirections.size());
  for (const Vec3& d : p.extraDirections) putVec(w, d);
  w.str(p.backend);
}
PreprocessParams getParams(ByteReader& r) {
  PreprocessParams p;
  p.sigma = r.f64("sigma");
  p.lambda = r.integer("lambda", kIntMin, kIntMax);
  p.crackTolerance = r.f64("crack tolerance");
  p.tolerance = r.f64("tolerance");
  p.fovDeg = r.f64("fov");
  p.res = r.integer("res", kIntMin, kIntMax);
  p.contactD = r.f64("contact distance");
  p.stops = r.integer("stops", kIntMin, kIntMax);
  p.fixed = getStrings(r, "fixed part names");
  p.separators = getStrings(r, "separator names");
  p.extraDirections.resize(r.count("user directions", 24));
  for (Vec3& d : p.extraDirections) d = getVec(r, "user direction");
  p.backend = r.str("backend");
  return p;
}

void putMesh(ByteWriter& w, const Mesh& m) {
  w.varint(m.vertices.size());
  for (const Vec3& v : m.vertices) putVec(w, v);
  w.varint(m.triangles.size());
  std::int64_t previous = 0;  // neighbouring triangles share vertices: code indices as differences
  for (const Tri& t : m.triangles) {
    w.svarint(std::int64_t{t[0]} - previous);
    w.svarint(std::int64_t{t[1]} - std::int64_t{t[0]});
    w.svarint(std::int64_t{t[2]} - std::int64_t{t[0]});
    previous = t[0];
  }
}
Mesh getMesh(ByteReader& r) {
  Mesh m;
  m.vertices.resize(r.count("shrunk mesh vertices", 24));
  for (Vec3& v : m.vertices) v = getVec(r, "shrunk mesh vertex");
  m.triangles.resize(r.count("shrunk mesh triangles", 3));
  const std::int64_t nv = static_cast<std::int64_t>(m.vertices.size());
  std::int64_t previous = 0;
  for (Tri& t : m.triangles) {
    const std::int64_t a = previous + r.svarint("triangle");
    const std::int64_t b = a + r.svarint("triangle");
    const std::int64_t c = a + r.svarint("triangle");
    if (a < 0 || b < 0 || c < 0 || a >= nv || b >= nv || c >= nv) r.fail("triangle refers to a missing vertex");
    t = {static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(c)};
    previous = a;
  }
  return m;
}

void putActions(ByteWriter& w, const PartActions& a) {
  w.varint(a.directions.size());
  for (const Vec3& d : a.directions) putVec(w, d);
  w.varint(a.singular.size());
  for (const SingularAction& s : a.singular) {
    putDirection(w, s.dir, a.directions);
    w.varint(s.blockers.size());
    PartGaps gaps;
    for (const SingularBlocker& b : s.blockers) {
      gaps.put(w, b.part);
      w.varint(b.mask);
    }
  }
  w.varint(a.dual.size());
  for (const DualAction& d : a.dual) {
    putDirection(w, d.primary, a.directions);
    putDirection(w, d.secondary, a.directions);
    w.varint(d.primaryBlockers.size());
    PartGaps pg;
    for (const PrimaryBlocker& b : d.primaryBlockers) {
      pg.put(w, b.part);
      w.svarint(b.firstBlockedStop);
    }
    w.varint(d.secondaryBlockers.size());
    PartGaps sg;
    for (const SecondaryBlocker& b : d.secondaryBlockers) {
      sg.put(w, b.part);
      w.varint(b.stops.size());
      int previousLast = -1;  // runs are sorted and disjoint: code the gap and the length
      for (const StopRange& s : b.stops) {
        w.varint(static_cast<std::uint64_t>(s.first - previousLast - 1));
        w.varint(static_cast<std::uint64_t>(s.last - s.first));
        previousLast = s.last;
      }
    }
  }
}
PartActions getActions(ByteReader& r, int partCount, int stops) {
  PartActions a;
  a.directions.resize(r.count("directions", 24));
  for (Vec3& d : a.directions) d = getVec(r, "direction");
  a.singular.resize(r.count("singular actions", 2));
  for (SingularAction& s : a.singular) {
    s.dir = getDirection(r, a.directions);
    s.blockers.resize(r.count("singular blockers", 2));
    PartGaps gaps;
    for (SingularBlocker& b : s.blockers) {
      b.part = gaps.get(r, partCount, "singular blocker");
      b.mask = r.varint("mask");
    }
  }
  a.dual.resize(r.count("dual actions", 4));
  for (DualAction& d : a.dual) {
    d.primary = getDirection(r, a.directions);
    d.secondary = getDirection(r, a.directions);
    d.primaryBlockers.resize(r.count("primary blockers", 2));
    PartGaps pg;
    for (PrimaryBlocker& b : d.primaryBlockers) {
      b.part = pg.get(r, partCount, "primary blocker");
      b.firstBlockedStop = r.integer("first blocked stop", kIntMin, kIntMax);
    }
    d.secondaryBlockers.resize(r.count("secondary blockers", 2));
    PartGaps sg;
    for (SecondaryBlocker& b : d.secondaryBlockers) {
      b.part = sg.get(r, partCount, "secondary blocker");
      b.stops.resize(r.count("stop ranges", 2));
      std::int64_t previousLast = -1;
      for (StopRange& s : b.stops) {
        const std::int64_t first = previousLast + 1 + static_cast<std::int64_t>(std::min<std::uint64_t>(r.varint("stop range"), kIntMax));
        const std::int64_t last = first + static_cast<std::int64_t>(std::min<std::uint64_t>(r.varint("stop range"), kIntMax));
        if (last >= stops) r.fail("stop range beyond the last stop");
        s = {static_cast<int>(first), static_cast<int>(last)};
        previousLast = last;
      }
    }
  }
  return a;
}

}  // namespace

std::string encodeStaticInfo(const StaticInfo& info) {
  ByteWriter w;
  putParams(w, info.params);
  w.str(info.modelHash);
  w.str(info.modelFile);
  w.str(info.backendUsed);
  w.f64(info.diameter);
  w.f64(info.delta);
  w.varint(info.partNames.size());
  for (std::size_t p = 0; p < info.partNames.size(); ++p) {
    w.str(info.partNames[p]);
    w.varint(static_cast<std::uint64_t>(info.partGroups[p]));
    w.u8(static_cast<std::uint8_t>((info.fixed[p] ? 1 : 0) | (info.separator[p] ? 2 : 0)));
  }
  w.varint(info.shrunkShapes.size());
  for (const Mesh& m : info.shrunkShapes) putMesh(w, m);
  putPairs(w, info.contacts);
  for (const PartActions& a : info.actions) putActions(w, a);  // one per part
  putPairs(w, info.unities);
  putStrings(w, info.warnings);
  const std::string payload = w.take();

  ByteWriter file;
  file.raw(kStaticInfoMagic);
  file.fixed32(static_cast<std::uint32_t>(StaticInfo::kFormatVersion));
  file.fixed32(0);
  file.fixed64(payload.size());
  file.fixed64(store::fnv1a64(payload));
  file.raw(payload);
  return file.take();
}

StaticInfo decodeStaticInfo(std::string_view bytes, const std::string& file) {
  if (bytes.size() < kStaticInfoMagic.size() || bytes.substr(0, kStaticInfoMagic.size()) != kStaticInfoMagic)
    throw InputError(file, "not a dismantle static-information file (wrong magic)");
  if (bytes.size() < kStaticInfoHeaderBytes) throw InputError(file, "truncated static-information file (no complete header)");
  ByteReader header(bytes.substr(0, kStaticInfoHeaderBytes), file);
  header.fixed64("magic");
  const std::uint32_t version = header.fixed32("version");
  if (version != static_cast<std::uint32_t>(StaticInfo::kFormatVersion))
    throw InputError(file, "static-information format version " + std::to_string(version) + ", this build reads version " +
                               std::to_string(StaticInfo::kFormatVersion) + "; run `dismantle preprocess` again");
  if (header.fixed32("reserved") != 0) throw InputError(file, "corrupt static-information file (unknown header flags)");
  const std::uint64_t length = header.fixed64("payload length");
  const std::uint64_t checksum = header.fixed64("checksum");
  const std::uint64_t actual = bytes.size() - kStaticInfoHeaderBytes;
  if (length > actual)
    throw InputError(file, "truncated static-information file (" + std::to_string(actual) + " of " + std::to_string(length) +
                               " payload bytes)");
  if (length < actual) throw InputError(file, "corrupt static-information file (" + std::to_string(actual - length) + " bytes of trailing data)");
  const std::string_view payload = bytes.substr(kStaticInfoHeaderBytes);
  if (store::fnv1a64(payload) != checksum) throw InputError(file, "corrupt static-information file (checksum mismatch)");

  ByteReader r(payload, file);
  StaticInfo info;
  info.params = getParams(r);
  info.modelHash = r.str("model hash");
  info.modelFile = r.str("model file");
  info.backendUsed = r.str("backend used");
  info.diameter = r.f64("diameter");
  info.delta = r.f64("delta");
  const std::size_t n = r.count("parts", 3);
  info.partNames.resize(n);
  info.partGroups.resize(n);
  info.fixed.resize(n);
  info.separator.resize(n);
  for (std::size_t p = 0; p < n; ++p) {
    info.partNames[p] = r.str("part name");
    info.partGroups[p] = static_cast<int>(std::min<std::uint64_t>(r.varint("part group"), kIntMax));
    const std::uint8_t flags = r.u8("part flags");
    if (flags > 3) r.fail("unknown part flags");
    info.fixed[p] = flags & 1;
    info.separator[p] = flags & 2;
  }
  info.shrunkShapes.resize(r.count("shrunk shapes", 2));
  for (Mesh& m : info.shrunkShapes) m = getMesh(r);
  info.contacts = getPairs(r, static_cast<int>(n), "contacts");
  if (n > r.left() / 3) r.fail("fewer action lists than parts");
  if (info.params.stops < 1) r.fail("stops must be positive");
  info.actions.resize(n);
  for (PartActions& a : info.actions) a = getActions(r, static_cast<int>(n), info.params.stops);
  info.unities = getPairs(r, static_cast<int>(n), "unities");
  info.warnings = getStrings(r, "warnings");
  if (!r.atEnd()) r.fail("unexpected data after the last section");
  if (std::string problem = validateStaticInfo(info); !problem.empty())
    throw InputError(file, "inconsistent static-information file: " + problem);
  return info;
}

}  // namespace dismantle
