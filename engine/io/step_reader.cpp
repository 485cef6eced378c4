// STEP and IGES through Open CASCADE's XCAF: the product structure (names, instances, placements)
// becomes shape occurrences (scene_parts.h), each distinct shape is tessellated once. Everything
// OCCT does happens under one lock (its reader sessions and the default messenger are global)
// with the messenger's printers replaced by a collector, so nothing is printed and failures
// become the InputError's message.
#include "engine/io/step_reader.h"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "engine/core/error.h"
#include "engine/io/file_bytes.h"

#if DISMANTLE_WITH_OCCT
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <IGESCAFControl_Reader.hxx>
#include <Interface_Check.hxx>
#include <Interface_CheckIterator.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_Printer.hxx>
#include <OSD.hxx>
#include <OSD_Signal.hxx>
#include <Poly_Triangulation.hxx>
#include <STEPCAFControl_Reader.hxx>
#include <STEPControl_Reader.hxx>
#include <Standard_ErrorHandler.hxx>
#include <Standard_Failure.hxx>
#include <StepBasic_ProductDefinition.hxx>
#include <StepData_StepModel.hxx>
#include <StepRepr_NextAssemblyUsageOccurrence.hxx>
#include <TCollection_AsciiString.hxx>
#include <TDF_Label.hxx>
#include <TDF_LabelSequence.hxx>
#include <TDF_Tool.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <TopExp_Explorer.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Face.hxx>
#include <Transfer_TransientProcess.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <XSControl_WorkSession.hxx>
#include <csignal>
#include <gp_Trsf.hxx>
#include <map>
#include <memory>
#include <mutex>
#include <string_view>

#include "engine/geometry/mesh_topology.h"
#include "engine/io/scene_parts.h"
#endif

namespace dismantle {
namespace {

std::size_t contentStart(const std::string& s) {
  std::size_t i = s.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  return i;
}

// The first and last few KiB of the file (the whole file when it is small).
std::pair<std::string, std::string> headAndTail(const std::string& path, std::size_t size) {
  constexpr std::size_t kProbe = 4096;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the file for reading");
  std::string head(std::min(size, kProbe), '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  std::string tail(std::min(size, kProbe), '\0');
  in.seekg(static_cast<std::streamoff>(size - tail.size()));
  in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  if (!in) throw InputError(path, "could not read the file");
  return {head, tail};
}

std::string lastLine(const std::string& s) {
  std::size_t end = s.find_last_not_of(" \t\r\n\x1a");  // \x1a: DOS end-of-file padding
  if (end == std::string::npos) return "";
  std::size_t begin = s.find_last_of("\r\n", end);
  begin = begin == std::string::npos ? 0 : begin + 1;
  return s.substr(begin, end + 1 - begin);
}

// A STEP exchange file (ISO 10303-21) must start with its magic and end with its terminator; a
// file cut short (a broken download or copy) lacks the latter, and OCCT would read what is
// there without complaint.
void checkStepText(const std::string& path, const LoadOptions& options) {
  const std::size_t size = checkInputFile(path, options);
  const auto [head, tail] = headAndTail(path, size);
  if (!looksLikeStep(head))
    throw InputError(path, "not a STEP file: it does not start with 'ISO-10303-21;' (the ISO 10303-21 header)");
  if (lastLine(tail).find("END-ISO-10303-21") == std::string::npos)
    throw InputError(path, "the STEP file is truncated: it does not end with 'END-ISO-10303-21;'");
}

// An IGES file is 80-column records whose column 73 names the section; the last record is the
// terminate section ('T').
void checkIgesText(const std::string& path, const LoadOptions& options) {
  const std::size_t size = checkInputFile(path, options);
  const auto [head, tail] = headAndTail(path, size);
  if (!looksLikeIges(head))
    throw InputError(path, "not an IGES file: its first record has no 'S' or 'G' section letter in column 73");
  const std::string last = lastLine(tail);
  if (last.size() < 73 || last[72] != 'T')
    throw InputError(path,
                     "the IGES file is truncated: its last record is not the terminate section ('T' in column 73)");
}

}  // namespace

bool looksLikeStep(const std::string& head) { return head.compare(contentStart(head), 12, "ISO-10303-21") == 0; }

bool looksLikeIges(const std::string& head) {
  if (!looksLikeText(head)) return false;
  const std::string line = head.substr(0, head.find_first_of("\r\n"));
  if (line.size() < 73 || (line[72] != 'S' && line[72] != 'G')) return false;
  // Columns 74-80: the record's sequence number (right-justified, space or zero padded).
  const std::string seq = line.substr(73, 7);
  return !seq.empty() &&
         std::all_of(seq.begin(), seq.end(), [](char c) { return c == ' ' || (c >= '0' && c <= '9'); }) &&
         seq.find_first_of("0123456789") != std::string::npos;
}

#if !DISMANTLE_WITH_OCCT

bool stepImportBuiltIn() { return false; }

namespace {
[[noreturn]] void notBuiltIn(const std::string& path, const char* format) {
  throw InputError(path, std::string(format) +
                             " import is not built in: this dismantle was built without Open CASCADE "
                             "(install libocct-data-exchange-dev, as setup.sh does, and rebuild)");
}
}  // namespace

std::vector<RawPart> readStepParts(const std::string& path, const LoadOptions& options, std::vector<std::string>*) {
  checkStepText(path, options);
  notBuiltIn(path, "STEP");
}

std::vector<RawPart> readIgesParts(const std::string& path, const LoadOptions& options, std::vector<std::string>*) {
  checkIgesText(path, options);
  notBuiltIn(path, "IGES");
}

#else

bool stepImportBuiltIn() { return true; }

namespace {

std::mutex& occtMutex() {
  static std::mutex m;
  return m;
}

// Collects what OCCT reports as failures instead of printing anything.
class CollectingPrinter : public Message_Printer {
 public:
  std::vector<std::string>& failures() const { return failures_; }

 protected:
  void send(const TCollection_AsciiString& text, const Message_Gravity gravity) const override {
    if (gravity >= Message_Fail && failures_.size() < 5) failures_.emplace_back(text.ToCString());
  }

 private:
  mutable std::vector<std::string> failures_;
};

// OCCT's translators guard each entity with OCC_CATCH_SIGNALS, which turns a crash inside them
// (a damaged file's mistyped or dangling reference makes them dereference a null handle) into a
// Standard_Failure, but only while OCCT's signal handlers are installed. Installed for the read
// alone, and only for the signals of a fault: the process's own handlers (the CLI's Ctrl-C, a
// sanitizer's SEGV report) are back afterwards.
class OcctFaultHandlers {
 public:
  OcctFaultHandlers() {
    for (int s = 1; s < NSIG; ++s) saved_[s] = sigaction(s, nullptr, &old_[s]) == 0;
    OSD::SetSignal(false);  // false: no floating-point traps
    for (int s = 1; s < NSIG; ++s)
      if (saved_[s] && !isFault(s)) sigaction(s, &old_[s], nullptr);
  }
  ~OcctFaultHandlers() {
    for (int s = 1; s < NSIG; ++s)
      if (saved_[s] && isFault(s)) sigaction(s, &old_[s], nullptr);
  }
  OcctFaultHandlers(const OcctFaultHandlers&) = delete;
  OcctFaultHandlers& operator=(const OcctFaultHandlers&) = delete;

 private:
  static bool isFault(int s) { return s == SIGSEGV || s == SIGBUS || s == SIGILL || s == SIGFPE; }
  struct sigaction old_[NSIG] = {};
  bool saved_[NSIG] = {};
};

// Replaces the default messenger's printers for the lifetime of this object.
class QuietMessenger {
 public:
  QuietMessenger() : messenger_(Message::DefaultMessenger()), printer_(new CollectingPrinter) {
    saved_ = messenger_->Printers();
    messenger_->ChangePrinters().Clear();
    messenger_->AddPrinter(printer_);
  }
  ~QuietMessenger() { messenger_->ChangePrinters() = saved_; }
  QuietMessenger(const QuietMessenger&) = delete;
  QuietMessenger& operator=(const QuietMessenger&) = delete;

  // " (OCCT: first failure; second ...)" or "".
  std::string failures() const {
    std::string s;
    for (const std::string& f : printer_->failures()) s += (s.empty() ? "" : "; ") + f;
    return s.empty() ? "" : " (Open CASCADE: " + s + ")";
  }

 private:
  Handle(Message_Messenger) messenger_;
  Handle(CollectingPrinter) printer_;
  Message_SequenceOfPrinters saved_;
};

// An XCAF document that is closed again however the reading ends.
class XcafDocument {
 public:
  XcafDocument() : app_(XCAFApp_Application::GetApplication()) { app_->NewDocument("MDTV-XCAF", doc_); }
  ~XcafDocument() {
    try {
      if (!doc_.IsNull() && doc_->IsOpened()) app_->Close(doc_);
    } catch (const Standard_Failure&) {
    }
  }
  XcafDocument(const XcafDocument&) = delete;
  XcafDocument& operator=(const XcafDocument&) = delete;
  Handle(TDocStd_Document) & doc() { return doc_; }

 private:
  Handle(XCAFApp_Application) app_;
  Handle(TDocStd_Document) doc_;
};

std::string trimmed(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") + 1 - b);
}

std::string labelName(const TDF_Label& label) {
  Handle(TDataStd_Name) name;
  if (!label.FindAttribute(TDataStd_Name::GetID(), name)) return "";
  return trimmed(TCollection_AsciiString(name->Get()).ToCString());  // UTF-8
}

// An instance's name, "" when it has none worth showing, so that the product's name (the caller's
// fallback) is used: many CAD systems leave the NEXT_ASSEMBLY_USAGE_OCCURRENCE unnamed, and OCCT
// then names the instance by its id ("NAUO12", "3"); OCCT's own writer names unnamed components
// by their XCAF label ("=>[0:1:1:2]").
std::string instanceName(const TDF_Label& component) {
  const std::string name = labelName(component);
  auto digits = [](std::string_view s) {
    return std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  const bool nauoId = name.compare(0, 4, "NAUO") == 0 && digits(std::string_view(name).substr(4));
  const bool labelEntryName = name.compare(0, 3, "=>[") == 0 && name.back() == ']';
  return nauoId || digits(name) || labelEntryName ? "" : name;
}

std::string labelEntry(const TDF_Label& label) {
  TCollection_AsciiString entry;
  TDF_Tool::Entry(label, entry);
  return entry.ToCString();
}

Eigen::Matrix4d matrixOf(const TopLoc_Location& loc) {
  const gp_Trsf t = loc.Transformation();
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = t.Value(r + 1, c + 1);  // includes the scale factor
  return m;
}

const char* statusText(IFSelect_ReturnStatus s) {
  switch (s) {
    case IFSelect_RetVoid:
      return "the file holds no data";
    case IFSelect_RetError:
      return "the file has errors";
    case IFSelect_RetFail:
      return "the file could not be read";
    case IFSelect_RetStop:
      return "reading was stopped";
    case IFSelect_RetDone:
      break;
  }
  return "unknown reader status";
}

// What OCCT could not read or translate: "" when nothing, else how many entities failed and the
// first complaint.
std::string damage(const Handle(XSControl_WorkSession) & session) {
  std::size_t failed = 0;
  std::string first;
  auto count = [&](const Interface_CheckIterator& checks) {
    for (checks.Start(); checks.More(); checks.Next()) {
      const Handle(Interface_Check)& check = checks.Value();
      if (check.IsNull() || !check->HasFailed()) continue;
      ++failed;
      if (first.empty() && check->NbFails() > 0 && check->CFail(1)) first = trimmed(check->CFail(1));
    }
  };
  if (session.IsNull()) return "";
  count(session->ModelCheckList(false));  // false: what loading found, no extra semantic pass
  if (const Handle(Transfer_TransientProcess) process = session->MapReader(); !process.IsNull())
    count(process->CheckList(false));
  if (failed == 0) return "";
  return std::to_string(failed) + " entit" + (failed == 1 ? "y" : "ies") + " could not be read or translated" +
         (first.empty() ? "" : " (first: " + first + ")");
}

// A NEXT_ASSEMBLY_USAGE_OCCURRENCE chain that leads back to where it started (an assembly that
// contains itself) sends OCCT's translator into unbounded recursion, a stack overflow no signal
// handler survives: found here first. Returns the instance names along the first cycle (in file
// order), quoted and separated by commas, or "" when there is none.
std::string assemblyCycle(const Handle(StepData_StepModel) & model) {
  if (model.IsNull()) return "";
  struct Use {
    const Standard_Transient* child;
    std::string name;
  };
  std::map<const Standard_Transient*, std::vector<Use> > children;
  std::vector<const Standard_Transient*> parents;  // in file order
  for (int i = 1; i <= model->NbEntities(); ++i) {
    const auto nauo = Handle(StepRepr_NextAssemblyUsageOccurrence)::DownCast(model->Value(i));
    if (nauo.IsNull()) continue;
    const Handle(StepBasic_ProductDefinition) parent = nauo->RelatingProductDefinition();
    const Handle(StepBasic_ProductDefinition) child = nauo->RelatedProductDefinition();
    if (parent.IsNull() || child.IsNull()) continue;
    const Handle(TCollection_HAsciiString) name = nauo->Name();
    auto& uses = children[parent.get()];
    if (uses.empty()) parents.push_back(parent.get());
    uses.push_back({child.get(), name.IsNull() ? "" : trimmed(name->ToCString())});
  }
  // Iterative depth-first search: 1 = on the current path, 2 = done.
  std::map<const Standard_Transient*, int> state;
  struct Frame {
    const Standard_Transient* node;
    std::size_t next;
    std::string via;  // the instance that led here
  };
  for (const Standard_Transient* root : parents) {
    if (state[root]) continue;
    std::vector<Frame> stack{{root, 0, ""}};
    state[root] = 1;
    while (!stack.empty()) {
      Frame& top = stack.back();
      const std::vector<Use>& uses = children[top.node];
      if (top.next == uses.size()) {
        state[top.node] = 2;
        stack.pop_back();
        continue;
      }
      const Use& use = uses[top.next++];
      int& seen = state[use.child];
      if (seen == 1) {
        std::string names;
        std::size_t k = stack.size();
        while (k > 0 && stack[k - 1].node != use.child) --k;
        for (std::size_t j = k; j < stack.size(); ++j) names += "'" + stack[j].via + "', ";
        return names + "'" + use.name + "'";
      }
      if (seen == 0) {
        seen = 1;
        stack.push_back({use.child, 0, use.name});
      }
    }
  }
  return "";
}

// One distinct shape of the product structure (an XCAF shape label that is not an assembly).
struct Prototype {
  TopoDS_Shape shape;  // without its own location (that goes into each occurrence's placement)
  std::string product, firstInstance;
  std::size_t uses = 0;
  std::shared_ptr<Mesh> mesh;
};

// Appends a face's triangulation (its nodes moved by the face's location, the winding flipped
// for a reversed face); returns false when the face has none.
bool appendFace(const TopoDS_Face& face, Mesh& mesh) {
  TopLoc_Location loc;
  const Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(face, loc);
  if (tri.IsNull() || tri->NbTriangles() == 0) return false;
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  const bool moved = !loc.IsIdentity();
  const gp_Trsf trsf = loc.Transformation();
  for (int i = 1; i <= tri->NbNodes(); ++i) {
    gp_Pnt p = tri->Node(i);
    if (moved) p.Transform(trsf);
    mesh.vertices.emplace_back(p.X(), p.Y(), p.Z());
  }
  const bool reversed = face.Orientation() == TopAbs_REVERSED;
  const int n = tri->NbNodes();
  for (int i = 1; i <= tri->NbTriangles(); ++i) {
    int a = 0, b = 0, c = 0;
    tri->Triangle(i).Get(a, b, c);
    if (a < 1 || b < 1 || c < 1 || a > n || b > n || c > n) continue;  // never seen; validate() would refuse it
    if (reversed) std::swap(b, c);
    mesh.triangles.push_back({base + static_cast<std::uint32_t>(a - 1), base + static_cast<std::uint32_t>(b - 1),
                              base + static_cast<std::uint32_t>(c - 1)});
  }
  return true;
}

// Faces meet at the same edge discretisation, so their shared nodes are bit-identical: welding
// them makes a closed shell a closed mesh. Triangles that welding collapses (at a degenerate
// edge, e.g. a sphere's pole) are dropped.
Mesh welded(const Mesh& soup) {
  Mesh m = weldIdenticalVertices(soup, nullptr);
  std::erase_if(m.triangles, [](const Tri& t) { return t[0] == t[1] || t[1] == t[2] || t[0] == t[2]; });
  return m;
}

std::string openness(const MeshTopology& topo) {
  std::string s = std::to_string(topo.boundaryEdges) + " boundary edge(s)";
  if (topo.nonManifoldEdges) s += ", " + std::to_string(topo.nonManifoldEdges) + " non-manifold edge(s)";
  if (topo.misorientedEdges) s += ", " + std::to_string(topo.misorientedEdges) + " misoriented edge(s)";
  return s;
}

// Where the reader's progress fraction stands when tessellation starts (reading and translating
// the file come before: OCCT reports nothing finer for them).
constexpr double kTranslationStart = 0.3, kTessellationStart = 0.5;

// Progress of the phases before tessellation, with the cancel check between them.
void reportPhase(const LoadOptions& options, double fraction, const std::string& what) {
  if (!options.task) return;
  options.task->throwIfCancelled();
  options.task->progress(fraction, what);
}

class XcafParts {
 public:
  XcafParts(const std::string& path, const LoadOptions& options, std::vector<std::string>* warnings)
      : path_(path), options_(options), warnings_(warnings) {}

  std::vector<RawPart> read(const Handle(TDocStd_Document) & doc) {
    const Handle(XCAFDoc_ShapeTool) tool = XCAFDoc_DocumentTool::ShapeTool(doc->Main());
    TDF_LabelSequence roots;
    tool->GetFreeShapes(roots);
    if (roots.IsEmpty()) throw InputError(path_, "the file has no shapes");
    std::vector<SceneStep> path;
    for (int i = 1; i <= roots.Length(); ++i) walk(roots.Value(i), i - 1, "", TopLoc_Location(), path);
    if (leaves_.empty()) throw InputError(path_, "the file has no shapes");
    tessellate();
    std::vector<ShapeOccurrence> occurrences;
    occurrences.reserve(leaves_.size());
    for (auto& [occurrence, proto] : leaves_) {
      occurrence.mesh = prototypes_[proto].mesh;
      occurrences.push_back(std::move(occurrence));
    }
    const PartRule rule =
        options_.partLevel == LoadOptions::PartLevel::TopLevel ? PartRule::TopLevel : PartRule::EachShape;
    return partsFromOccurrences(occurrences, rule);
  }

 private:
  void walk(const TDF_Label& label, int child, const std::string& instance, const TopLoc_Location& loc,
            std::vector<SceneStep>& path) {
    if (path.size() >= 1000) throw InputError(path_, "the product structure is deeper than 1000 levels");
    const std::string product = labelName(label);
    path.push_back({child, instance.empty() ? product : instance, false});
    if (XCAFDoc_ShapeTool::IsAssembly(label)) {
      TDF_LabelSequence components;
      XCAFDoc_ShapeTool::GetComponents(label, components, false);
      for (int i = 1; i <= components.Length(); ++i) {
        const TDF_Label& component = components.Value(i);
        TDF_Label referred;
        if (!XCAFDoc_ShapeTool::GetReferredShape(component, referred)) continue;
        walk(referred, i - 1, instanceName(component), loc * XCAFDoc_ShapeTool::GetLocation(component), path);
      }
    } else {
      const TopoDS_Shape shape = XCAFDoc_ShapeTool::GetShape(label);
      if (!shape.IsNull()) {
        if (leaves_.size() >= options_.maxParts)
          throw InputError(path_, "more than " + std::to_string(options_.maxParts) + " part instances (the limit)");
        auto [it, inserted] = prototypeOf_.try_emplace(labelEntry(label), prototypes_.size());
        if (inserted) {
          Prototype p;
          p.shape = shape.Located(TopLoc_Location());
          p.product = product;
          p.firstInstance = path.back().name;
          prototypes_.push_back(std::move(p));
        }
        ++prototypes_[it->second].uses;
        ShapeOccurrence o;
        o.path = path;
        o.path.back().isShape = true;
        o.model = matrixOf(loc * shape.Location());
        o.fallbackName = product.empty() ? "shape" + std::to_string(it->second + 1) : product;
        leaves_.emplace_back(std::move(o), it->second);
      }
    }
    path.pop_back();
  }

  void tessellate() {
    std::size_t triangles = 0;
    for (std::size_t i = 0; i < prototypes_.size(); ++i) {
      reportShape(i);
      Prototype& p = prototypes_[i];
      p.mesh = std::make_shared<Mesh>();
      Bnd_Box box;
      BRepBndLib::Add(p.shape, box, false);
      if (box.IsVoid()) continue;  // no geometry: buildAssembly drops the part and says so
      const double diagonal = std::sqrt(box.SquareExtent());
      if (!(diagonal > 0) || !std::isfinite(diagonal)) continue;
      const double deflection = options_.tessellation.deflection * diagonal;
      const TopoDS_Shape shape = sewLooseFaces(p.shape, 0.1 * deflection);
      BRepMesh_IncrementalMesh mesher(shape, deflection, false, options_.tessellation.angle, true);
      Mesh& mesh = *p.mesh;
      std::size_t untessellated = 0, shells = 0, shellIndex = 0;
      for (TopExp_Explorer e(shape, TopAbs_SHELL); e.More(); e.Next()) ++shells;
      auto addShell = [&](const TopoDS_Shape& shellShape, bool inSolid) {
        ++shellIndex;
        Mesh soup;
        for (TopExp_Explorer f(shellShape, TopAbs_FACE); f.More(); f.Next())
          if (!appendFace(TopoDS::Face(f.Current()), soup)) ++untessellated;
        Mesh shell = welded(soup);
        const MeshTopology topo = buildTopology(shell);
        if (topo.boundaryEdges || topo.nonManifoldEdges || topo.misorientedEdges) {
          warn(p, "shell " + std::to_string(shellIndex) + " of " + std::to_string(shells) +
                      " is not closed after tessellation (" + openness(topo) + ")");
        } else if (!inSolid && signedVolume6(shell) < 0) {
          // A closed shell outside a solid (sewn surfaces) has no side that is known to be
          // outside: make it face outwards. A solid's shells keep theirs (a cavity faces in).
          for (Tri& t : shell.triangles) std::swap(t[1], t[2]);
        }
        mesh.append(shell);
      };
      for (TopExp_Explorer solid(shape, TopAbs_SOLID); solid.More(); solid.Next())
        for (TopExp_Explorer e(solid.Current(), TopAbs_SHELL); e.More(); e.Next()) addShell(e.Current(), true);
      for (TopExp_Explorer e(shape, TopAbs_SHELL, TopAbs_SOLID); e.More(); e.Next()) addShell(e.Current(), false);
      Mesh loose;  // faces in no shell (surfaces sewing could not join)
      std::size_t looseFaces = 0;
      for (TopExp_Explorer f(shape, TopAbs_FACE, TopAbs_SHELL); f.More(); f.Next()) {
        ++looseFaces;
        if (!appendFace(TopoDS::Face(f.Current()), loose)) ++untessellated;
      }
      if (looseFaces) {
        const Mesh surface = welded(loose);
        const MeshTopology topo = buildTopology(surface);
        if (topo.boundaryEdges || topo.nonManifoldEdges || topo.misorientedEdges)
          warn(p, std::to_string(looseFaces) + " face(s) outside any shell do not form a closed surface (" +
                      openness(topo) + ")");
        mesh.append(surface);
      }
      if (untessellated) warn(p, std::to_string(untessellated) + " face(s) could not be tessellated and are missing");
      triangles += mesh.triangleCount() * p.uses;
      if (triangles > options_.maxTriangles)
        throw InputError(path_, "the tessellation has more than " + std::to_string(options_.maxTriangles) +
                                    " triangles (the limit; a larger tessellation deflection gives fewer)");
    }
  }

  // Polls the cancel check before each shape; reports "tessellating 12 of 40 shapes" for at most
  // about 50 of them, since each new text is a new stage a progress display may keep.
  void reportShape(std::size_t i) const {
    TaskContext* task = options_.task;
    if (!task) return;
    task->throwIfCancelled();
    const std::size_t n = prototypes_.size(), every = std::max<std::size_t>(1, n / 50);
    if (i % every != 0) return;
    task->progress(kTessellationStart + (1 - kTessellationStart) * double(i) / double(n),
                   "tessellating " + std::to_string(i + 1) + " of " + std::to_string(n) + " shapes");
  }

  // Surface models (IGES trimmed surfaces, STEP face sets) come as faces that share no edges:
  // sewn within `tolerance` into shells, they tessellate into closed meshes where they close.
  // Solids and shells stay as they are.
  static TopoDS_Shape sewLooseFaces(const TopoDS_Shape& shape, double tolerance) {
    BRepBuilderAPI_Sewing sewing(tolerance);
    std::size_t loose = 0;
    for (TopExp_Explorer f(shape, TopAbs_FACE, TopAbs_SHELL); f.More(); f.Next(), ++loose) sewing.Add(f.Current());
    if (loose == 0) return shape;
    sewing.Perform();
    const TopoDS_Shape sewn = sewing.SewedShape();
    if (sewn.IsNull()) return shape;
    BRep_Builder builder;
    TopoDS_Compound all;
    builder.MakeCompound(all);
    for (TopExp_Explorer e(shape, TopAbs_SOLID); e.More(); e.Next()) builder.Add(all, e.Current());
    for (TopExp_Explorer e(shape, TopAbs_SHELL, TopAbs_SOLID); e.More(); e.Next()) builder.Add(all, e.Current());
    builder.Add(all, sewn);
    return all;
  }

  void warn(const Prototype& p, const std::string& problem) {
    if (!warnings_) return;
    std::string who = "part '" + p.firstInstance + "'";
    if (!p.product.empty() && p.product != p.firstInstance) who += " (product '" + p.product + "')";
    if (p.uses > 1) who += " and its " + std::to_string(p.uses - 1) + " other instance(s)";
    warnings_->push_back(who + ": " + problem);
  }

  const std::string& path_;
  const LoadOptions& options_;
  std::vector<std::string>* warnings_;
  std::vector<Prototype> prototypes_;
  std::map<std::string, std::size_t> prototypeOf_;  // label entry -> prototype
  std::vector<std::pair<ShapeOccurrence, std::size_t> > leaves_;
};

void checkMeshOptions(const std::string& path, const LoadOptions& options) {
  if (const std::string problem = options.tessellation.problem(); !problem.empty()) throw InputError(path, problem);
}

template <class Reader>
std::vector<RawPart> readWithXcaf(const std::string& path, const LoadOptions& options,
                                  std::vector<std::string>* warnings, const char* format) {
  checkMeshOptions(path, options);
  std::lock_guard<std::mutex> lock(occtMutex());
  QuietMessenger quiet;
  OcctFaultHandlers faults;
  // Outside the guarded block, so that they are destroyed (the document closed) even when a fault
  // jumps back to it.
  XcafDocument document;
  Reader reader;
  try {
    OCC_CATCH_SIGNALS  // a fault outside OCCT's own guards: a Standard_Failure here
        reader.SetNameMode(true);
    reader.SetColorMode(true);
    reader.SetLayerMode(false);
    reportPhase(options, 0.0, std::string("reading the ") + format + " file");
    const IFSelect_ReturnStatus status = reader.ReadFile(path.c_str());
    if (status != IFSelect_RetDone)
      throw InputError(path,
                       std::string("not a readable ") + format + " file: " + statusText(status) + quiet.failures());
    int roots = 0;
    if constexpr (std::is_same_v<Reader, STEPCAFControl_Reader>) {
      if (const std::string instances = assemblyCycle(reader.ChangeReader().StepModel()); !instances.empty())
        throw InputError(path,
                         "the product structure is cyclic: an assembly contains itself (through " + instances + ")");
      roots = reader.ChangeReader().NbRootsForTransfer();
    } else {
      roots = reader.NbRootsForTransfer();
    }
    if (roots == 0)
      throw InputError(path, std::string("the ") + format + " file has no shapes to transfer" + quiet.failures());
    Handle(XSControl_WorkSession) session;
    if constexpr (std::is_same_v<Reader, STEPCAFControl_Reader>)
      session = reader.ChangeReader().WS();
    else
      session = reader.WS();
    reportPhase(options, kTranslationStart, std::string("translating the ") + format + " shapes");
    if (!reader.Transfer(document.doc())) {
      const std::string problems = damage(session);
      throw InputError(path, std::string("Open CASCADE could not translate the ") + format + " shapes" +
                                 (problems.empty() ? quiet.failures() : ": " + problems));
    }
    if (const std::string problems = damage(session); !problems.empty() && warnings)
      warnings->push_back(std::string("the ") + format + " file is damaged: " + problems +
                          "; parts may be missing or incomplete");
    XcafParts parts(path, options, warnings);
    return parts.read(document.doc());
  } catch (const Standard_Failure& e) {
    const char* what = e.GetMessageString();
    const std::string detail = what && *what ? what : e.DynamicType()->Name();
    if (e.IsKind(STANDARD_TYPE(OSD_Signal)))  // a fault caught by OCC_CATCH_SIGNALS
      throw InputError(path, std::string("the ") + format + " file seems damaged: Open CASCADE faulted reading it (" +
                                 detail + ")" + quiet.failures());
    throw InputError(path,
                     std::string("Open CASCADE failed reading the ") + format + " file: " + detail + quiet.failures());
  }
}

}  // namespace

std::vector<RawPart> readStepParts(const std::string& path, const LoadOptions& options,
                                   std::vector<std::string>* warnings) {
  checkStepText(path, options);
  return readWithXcaf<STEPCAFControl_Reader>(path, options, warnings, "STEP");
}

std::vector<RawPart> readIgesParts(const std::string& path, const LoadOptions& options,
                                   std::vector<std::string>* warnings) {
  checkIgesText(path, options);
  return readWithXcaf<IGESCAFControl_Reader>(path, options, warnings, "IGES");
}

#endif

}  // namespace dismantle
