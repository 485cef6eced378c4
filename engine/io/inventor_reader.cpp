#include "engine/io/inventor_reader.h"

#include <Inventor/SoDB.h>
#include <Inventor/SoInput.h>
#include <Inventor/SoPath.h>
#include <Inventor/SoPrimitiveVertex.h>
#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/errors/SoDebugError.h>
#include <Inventor/errors/SoReadError.h>
#include <Inventor/nodes/SoGroup.h>
#include <Inventor/nodes/SoLabel.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoShape.h>

#include <cstring>
#include <mutex>
#include <new>
#include <unordered_map>

#include "engine/core/error.h"
#include "engine/io/file_bytes.h"
#include "engine/io/inventor_checks.h"
#include "engine/io/scene_parts.h"

namespace dismantle {
namespace {

// Coin keeps global state (the type system, name dictionaries, error handlers): one user at a time.
std::mutex& coinMutex() {
  static std::mutex m;
  return m;
}

// Collects Coin's error messages instead of letting it print them, so they reach the InputError.
void collectError(const SoError* error, void* data) {
  auto* messages = static_cast<std::vector<std::string>*>(data);
  if (messages->size() < 20) messages->push_back(error->getDebugString().getString());
}

class ErrorCapture {
 public:
  ErrorCapture() {
    SoReadError::setHandlerCallback(collectError, &messages);
    SoDebugError::setHandlerCallback(collectError, &messages);
  }
  ~ErrorCapture() {
    SoReadError::setHandlerCallback(nullptr, nullptr);
    SoDebugError::setHandlerCallback(nullptr, nullptr);
  }
  std::string text() const {
    std::string s;
    for (const std::string& m : messages) {
      std::string one = m;
      while (!one.empty() && (one.back() == '\n' || one.back() == ' ')) one.pop_back();
      std::string clean;  // one line, single spaces
      for (char c : one) {
        if (c == '\n' || c == '\t') c = ' ';
        if (c != ' ' || (!clean.empty() && clean.back() != ' ')) clean.push_back(c);
      }
      s += (s.empty() ? "" : "; ") + clean;
    }
    return s;
  }
  std::vector<std::string> messages;
};

// Welds corners with bit-identical coordinates, so a Cube's six faces form one closed mesh.
struct PointKey {
  float x, y, z;
  bool operator==(const PointKey& o) const { return std::memcmp(this, &o, sizeof *this) == 0; }
};
struct PointHash {
  std::size_t operator()(const PointKey& k) const {
    std::uint32_t b[3];
    std::memcpy(b, &k, sizeof b);
    std::size_t h = b[0];
    h = h * 0x9E3779B97F4A7C15ull ^ b[1];
    h = h * 0x9E3779B97F4A7C15ull ^ b[2];
    return h;
  }
};

struct Traversal {
  const LoadOptions* options = nullptr;
  std::vector<ShapeOccurrence> occurrences;
  std::shared_ptr<Mesh> current;
  std::unordered_map<PointKey, std::uint32_t, PointHash> weld;
  std::unordered_map<const SoNode*, std::string> nameCache;
  std::size_t triangles = 0;
  bool overLimit = false;
  std::string unsafe;  // why a shape cannot be handed to Coin (inventor_checks.h); stops the traversal

  // A node's part name: the first-child Label's text, else its DEF name. Coin writes shared
  // unnamed nodes as "DEF _+0" and reads that back as the name "_": it means no name.
  const std::string& nameOf(const SoNode* node) {
    auto [it, inserted] = nameCache.try_emplace(node);
    if (!inserted) return it->second;
    if (node->isOfType(SoGroup::getClassTypeId())) {
      const auto* g = static_cast<const SoGroup*>(node);
      if (g->getNumChildren() > 0 && g->getChild(0)->isOfType(SoLabel::getClassTypeId()))
        it->second = static_cast<const SoLabel*>(g->getChild(0))->label.getValue().getString();
    }
    if (it->second.empty()) {
      std::string n = node->getName().getString();
      if (n != "_" && n.rfind("_+", 0) != 0) it->second = n;
    }
    return it->second;
  }
};

SoCallbackAction::Response beginShape(void* data, SoCallbackAction* action, const SoNode* node) {
  auto* t = static_cast<Traversal*>(data);
  if (t->overLimit) return SoCallbackAction::ABORT;
  // Before Coin generates the shape's triangles: it would read its arrays at any index given.
  t->unsafe = unsafeShapeInput(action->getState(), static_cast<const SoShape*>(node));
  if (!t->unsafe.empty()) return SoCallbackAction::ABORT;
  const SoPath* path = action->getCurPath();
  ShapeOccurrence o;
  for (int i = 1; i < path->getLength(); ++i)  // node 0 is the root readAll made
    o.path.push_back({path->getIndex(i), t->nameOf(path->getNode(i)), i == path->getLength() - 1});
  const SbMatrix& m = action->getModelMatrix();
  // Coin's matrices act on row vectors (p' = p·M): transpose into column convention.
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) o.model(r, c) = static_cast<double>(m[c][r]);
  if (!o.model.allFinite()) {
    t->unsafe = std::string(node->getTypeId().getName().getString()) + ": its transformation is not finite";
    return SoCallbackAction::ABORT;
  }
  t->current = std::make_shared<Mesh>();
  t->weld.clear();
  o.mesh = t->current;
  o.precision = 0x1p-24;  // Coin stores coordinates as float
  t->occurrences.push_back(std::move(o));
  return SoCallbackAction::CONTINUE;
}

std::uint32_t corner(Traversal* t, const SoPrimitiveVertex* v) {
  const SbVec3f& p = v->getPoint();
  PointKey key{p[0], p[1], p[2]};
  auto [it, inserted] = t->weld.try_emplace(key, static_cast<std::uint32_t>(t->current->vertices.size()));
  if (inserted) t->current->vertices.emplace_back(p[0], p[1], p[2]);
  return it->second;
}

void addTriangle(void* data, SoCallbackAction*, const SoPrimitiveVertex* a, const SoPrimitiveVertex* b,
                 const SoPrimitiveVertex* c) {
  auto* t = static_cast<Traversal*>(data);
  if (t->overLimit || !t->current || !t->unsafe.empty()) return;
  for (const SoPrimitiveVertex* v : {a, b, c})
    for (int k = 0; k < 3; ++k)
      if (absurdCoordinate(v->getPoint()[k])) {
        t->unsafe = "a shape's triangles have corners that are not finite points within ±1e12 (absurd sizes)";
        return;
      }
  if (++t->triangles > t->options->maxTriangles) {
    t->overLimit = true;
    return;
  }
  t->current->triangles.push_back({corner(t, a), corner(t, b), corner(t, c)});
}

SoCallbackAction::Response endShape(void* data, SoCallbackAction*, const SoNode*) {
  auto* t = static_cast<Traversal*>(data);
  t->current.reset();
  return t->overLimit || !t->unsafe.empty() ? SoCallbackAction::ABORT : SoCallbackAction::CONTINUE;
}

PartRule ruleFor(LoadOptions::PartLevel level) {
  switch (level) {
    case LoadOptions::PartLevel::Shape: return PartRule::EachShape;
    case LoadOptions::PartLevel::TopLevel: return PartRule::TopLevel;
    case LoadOptions::PartLevel::NamedNode: return PartRule::NearestNamedNode;
    case LoadOptions::PartLevel::Auto: break;
  }
  return PartRule::NearestNamedGroup;
}

}  // namespace

std::vector<RawPart> readInventorParts(const std::string& path, const LoadOptions& options, std::vector<std::string>* warnings) {
  // Existence, size and readability get our own messages first.
  checkInputFile(path, options);
  std::lock_guard<std::mutex> lock(coinMutex());
  static std::once_flag initOnce;
  std::call_once(initOnce, [] { SoDB::init(); });

  ErrorCapture errors;
  SoInput in;
  if (!in.openFile(path.c_str(), /*okIfNotFound=*/TRUE)) throw InputError(path, "cannot open the file for reading");
  if (!in.isValidFile()) throw InputError(path, "not an Open Inventor or VRML file (no valid '#Inventor' or '#VRML' header)");
  SoSeparator* root = nullptr;
  try {
    root = SoDB::readAll(&in);
  } catch (const std::bad_alloc&) {
    // A binary file's value count is allocated as read (SoMField::allocValues): nothing to check
    // before Coin acts on it, but the allocation fails and unwinds to here.
    throw InputError(path, "Coin could not allocate what the file asks for (a count in it is absurd)");
  }
  if (!root) {
    const std::string why = errors.text();
    throw InputError(path, "not a readable Open Inventor / VRML file" + (why.empty() ? std::string() : ": " + why));
  }
  root->ref();
  struct Unref {
    SoSeparator* r;
    ~Unref() { r->unref(); }
  } unref{root};
  if (warnings && !errors.messages.empty()) warnings->push_back("Coin: " + errors.text());
  errors.messages.clear();

  Traversal t;
  t.options = &options;
  SoCallbackAction action;
  action.addPreCallback(SoShape::getClassTypeId(), beginShape, &t);
  action.addTriangleCallback(SoShape::getClassTypeId(), addTriangle, &t);
  action.addPostCallback(SoShape::getClassTypeId(), endShape, &t);
  action.apply(root);
  if (!t.unsafe.empty()) throw InputError(path, "unsafe to read: " + t.unsafe);
  if (t.overLimit) throw InputError(path, "more than " + std::to_string(options.maxTriangles) + " triangles (the limit)");
  if (warnings && !errors.messages.empty()) warnings->push_back("Coin: " + errors.text());
  if (t.occurrences.size() > options.maxParts)
    throw InputError(path, std::to_string(t.occurrences.size()) + " shapes exceed the limit of " + std::to_string(options.maxParts) + " parts");
  if (t.triangles == 0) throw InputError(path, "the scene has no shapes with triangles");
  // Point sets, line sets and 2D text give no triangles: not parts.
  const std::size_t before = t.occurrences.size();
  std::erase_if(t.occurrences, [](const ShapeOccurrence& o) { return o.mesh->triangles.empty(); });
  if (warnings && t.occurrences.size() < before)
    warnings->push_back(std::to_string(before - t.occurrences.size()) + " shape(s) without triangles ignored");
  return partsFromOccurrences(t.occurrences, ruleFor(options.partLevel));
}

}  // namespace dismantle

// Leaks that are the libraries' own, kept out of LeakSanitizer's reports (the sanitizer build and
// the fuzz targets): here because this file is linked wherever a model is read; a file of its own
// in the static library would not be.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)  // clang (the fuzz build) does not define GCC's macro
#define DISMANTLE_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(DISMANTLE_ASAN)
// Coin: SoDB::init allocates global fields it never frees (SoSFTime "realTime"), and the part of a
// scene it had read stays allocated when an absurd count in a binary file makes an allocation
// throw. Open CASCADE (libTK*): its STEP reader keeps entities of a malformed file it gave up on.
extern "C" const char* __lsan_default_suppressions() { return "leak:libCoin.so\nleak:libTK\n"; }
#endif
