// STEP and IGES import (engine/io/step_reader.h, issue 13): the CAx-IF AS1 assembly gives the
// parts, names and placements of the GLB that OCCT derived from it (tests/data/step_as1-oc-214),
// closed meshes, the tessellation options work, hostile files are refused with a clear message,
// and an IGES file written here by OCCT reads back.
#include "engine/io/step_reader.h"

#include <doctest/doctest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "engine/core/error.h"
#include "engine/geometry/mesh_topology.h"
#include "engine/io/load.h"

#if DISMANTLE_WITH_OCCT
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <IGESCAFControl_Writer.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <STEPCAFControl_Writer.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <gp_Trsf.hxx>
#endif

using namespace dismantle;
namespace fs = std::filesystem;

namespace {

const std::string kStep = std::string(DISMANTLE_TEST_DATA) + "/step_as1-oc-214/as1-oc-214.stp";
const std::string kGlb = std::string(DISMANTLE_TEST_DATA) + "/step_as1-oc-214/derived/as1-oc-214.glb";

struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("dismantle_step_" + std::to_string(::getpid()));
  Scratch() { fs::create_directories(dir); }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  std::string write(const std::string& name, const std::string& bytes) const {
    const std::string p = (dir / name).string();
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }
};

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The loader's message for this file; fails the test when it loads.
std::string errorOf(const std::string& path, const LoadOptions& options = {}) {
  try {
    loadAssembly(path, options);
  } catch (const InputError& e) {
    CHECK(e.file() == path);
    return e.what();
  }
  FAIL("loaded without an error: " << path);
  return "";
}

Vec3 centre(const Aabb& b) { return 0.5 * (b.lo + b.hi); }

}  // namespace

TEST_CASE("STEP and IGES content sniffing") {
  CHECK(looksLikeStep("ISO-10303-21;\nHEADER;"));
  CHECK(looksLikeStep("\xEF\xBB\xBF  ISO-10303-21;"));
  CHECK_FALSE(looksLikeStep("ISO-10303-2"));
  CHECK_FALSE(looksLikeStep("o part\nv 0 0 0\n"));
  const std::string start = std::string(72, ' ') + "S      1\n";
  CHECK(looksLikeIges(start));
  CHECK(looksLikeIges(std::string(72, ' ') + "G0000001"));
  CHECK_FALSE(looksLikeIges(std::string(72, ' ') + "X      1"));
  CHECK_FALSE(looksLikeIges("S      1\n"));
}

TEST_CASE("a STEP or IGES file in a build without Open CASCADE says it is not built in") {
  if (stepImportBuiltIn()) return;  // covered by the cases below
  CHECK(errorOf(kStep).find("STEP import is not built in") != std::string::npos);
}

TEST_CASE("step_as1-oc-214: the STEP gives the parts, names and placements of the derived GLB") {
  if (!stepImportBuiltIn()) return;
  const Assembly step = loadAssembly(kStep);
  const Assembly glb = loadAssembly(kGlb);  // OCCT's glTF export: metres, the STEP is in mm
  constexpr double kMetre = 1000.0;
  CHECK(step.format == "step");
  CHECK(step.warnings.empty());
  // 18 leaf instances of 5 products (nut, rod, bolt, l-bracket, plate); 9 = distinct (product, R).
  REQUIRE(step.parts.size() == 18);
  CHECK(step.meshes.size() == 5);
  CHECK(step.groups.size() == 9);
  REQUIRE(glb.parts.size() == step.parts.size());
  CHECK(step.parts[0].name == "nut_1");
  CHECK(step.parts[3].name == "bolt_1");
  CHECK(step.parts[5].name == "bolt_1#2");  // instance names repeat in the sub-assemblies
  CHECK(step.parts[10].name == "plate_1");
  CHECK(step.diameter == doctest::Approx(263.735).epsilon(1e-4));
  // Both are tessellations of the same surfaces: OCCT's export at 0.001·L, ours at 0.001 of each
  // part's diagonal; vertices lie on the surface, so a bounding box is off by at most the
  // coarser deflection.
  const double tolerance = 0.001 * step.diameter + 1e-6 * step.diameter;
  std::size_t stepTriangles = 0, glbTriangles = 0;
  for (std::size_t i = 0; i < step.parts.size(); ++i) {
    const int p = static_cast<int>(i);
    CAPTURE(step.parts[i].name);
    CHECK(step.parts[i].name == glb.parts[i].name);
    const Aabb a = step.partBox(p), b = glb.partBox(p);
    CHECK((centre(a) - kMetre * centre(b)).norm() <= tolerance);
    CHECK((a.hi - a.lo - kMetre * (b.hi - b.lo)).cwiseAbs().maxCoeff() <= 2 * tolerance);
    // The placement as the file gave it: the product structure's, the same as the GLB nodes'.
    CHECK((step.parts[i].fileRotation - glb.parts[i].fileRotation).cwiseAbs().maxCoeff() < 1e-6);
    CHECK((step.parts[i].fileTranslation - kMetre * glb.parts[i].fileTranslation).norm() < 1e-3);
    // Same part groups as the GLB's (which finds them from geometry identity).
    CHECK(step.parts[i].group == glb.parts[i].group);
    const std::size_t ts = step.shapeOf(p).triangleCount(), tg = glb.shapeOf(p).triangleCount();
    CHECK(ts >= tg / 2);
    CHECK(ts <= 2 * tg);
    stepTriangles += ts;
    glbTriangles += tg;
  }
  CHECK(glbTriangles == 6472);
  CHECK(stepTriangles == step.triangleCount());
  MESSAGE("AS1 STEP: " << stepTriangles << " triangles (the GLB: " << glbTriangles << ")");
  // Solids are closed by construction, and the welded tessellation keeps them closed.
  for (const Mesh& m : step.meshes) {
    const MeshTopology topo = buildTopology(m);
    CHECK(topo.closedManifold());
    CHECK(signedVolume6(m) > 0);  // outward
  }
}

TEST_CASE("step_as1-oc-214: part levels and tessellation options") {
  if (!stepImportBuiltIn()) return;
  LoadOptions top;
  top.partLevel = LoadOptions::PartLevel::TopLevel;
  const Assembly subassemblies = loadAssembly(kStep, top);
  REQUIRE(subassemblies.parts.size() == 4);
  CHECK(subassemblies.parts[0].name == "rod-assembly_1");
  CHECK(subassemblies.parts[1].name == "l-bracket-assembly_1");
  CHECK(subassemblies.parts[2].name == "plate_1");
  CHECK(subassemblies.parts[3].name == "l-bracket-assembly_2");

  const std::size_t standard = loadAssembly(kStep).triangleCount();
  LoadOptions coarse, fine;
  coarse.tessellation.deflection = 0.02;
  coarse.tessellation.angle = 1.0;
  fine.tessellation.deflection = 0.0002;
  fine.tessellation.angle = 0.2;
  const Assembly c = loadAssembly(kStep, coarse), f = loadAssembly(kStep, fine);
  CHECK(c.triangleCount() < standard);
  CHECK(f.triangleCount() > standard);
  CHECK(c.parts.size() == 18);
  CHECK(f.groups.size() == 9);
  CHECK(f.warnings.empty());

  LoadOptions bad;
  bad.tessellation.deflection = 0;
  CHECK(errorOf(kStep, bad).find("deflection must be in (0, 0.1]") != std::string::npos);
  bad.tessellation.deflection = 0.001;
  bad.tessellation.angle = -1;
  CHECK(errorOf(kStep, bad).find("angle must be in") != std::string::npos);
  LoadOptions few;
  few.maxTriangles = 1000;
  CHECK(errorOf(kStep, few).find("more than 1000 triangles") != std::string::npos);
}

TEST_CASE("hostile STEP files get a clear error naming the file") {
  Scratch s;
  const std::string text = readAll(kStep);
  REQUIRE(text.size() > 100000);
  CHECK(errorOf(s.write("cut.stp", text.substr(0, text.size() / 2))).find("truncated") != std::string::npos);
  CHECK(errorOf(s.write("empty.step", "")).find("file is empty") != std::string::npos);
  CHECK(errorOf(s.write("words.stp", "this is not a STEP file\n")).find("says STEP") != std::string::npos);
  CHECK(errorOf(s.write("noise.STEP", std::string("\x01\x02\x00\xff", 4) + std::string(4000, '\x07')))
            .find("content is binary data") != std::string::npos);
  const std::string obj = readAll(std::string(DISMANTLE_TEST_DATA) + "/step_as1-oc-214/derived/as1-oc-214.obj");
  CHECK(errorOf(s.write("obj.stp", obj)).find("says STEP") != std::string::npos);
  CHECK(errorOf(s.write("step.obj", text)).find("the content is STEP") != std::string::npos);
  CHECK(errorOf(s.write("step.igs", text)).find("the content is STEP") != std::string::npos);
  if (!stepImportBuiltIn()) return;
  // Whole-looking files that OCCT must judge: a syntax error, no data, references to entities
  // that are not there (the first half of the data section, properly terminated).
  const std::size_t data = text.find("DATA;");
  REQUIRE(data != std::string::npos);
  const std::string end = "ENDSEC;\nEND-ISO-10303-21;\n";
  CHECK(errorOf(s.write("header_only.stp", text.substr(0, data) + "DATA;\n" + end)).find("no shapes") !=
        std::string::npos);
  const std::size_t cut = text.find("\n#", text.size() / 2);
  CHECK(errorOf(s.write("syntax.stp", text.substr(0, cut) + "\n#99999 = CARTESIAN_POINT('',((;\n" + end))
            .find("not a readable STEP file") != std::string::npos);
  // Dangling references: OCCT reads what it can; either an error or a (partial) assembly, never a crash.
  const std::string dangling = s.write("dangling.stp", text.substr(0, cut) + "\n" + end);
  try {
    const Assembly as = loadAssembly(dangling);
    CHECK(as.parts.size() <= 18);
  } catch (const InputError& e) {
    CHECK(e.file() == dangling);
  }
  // An assembly that contains itself, directly or through its parent: OCCT would recurse until the
  // stack overflows.
  const std::string nut = "NEXT_ASSEMBLY_USAGE_OCCURRENCE('1','nut_1','',#39,#742,";
  const std::size_t at = text.find(nut);
  REQUIRE(at != std::string::npos);
  const std::pair<const char*, const char*> cycles[] = {{"#39,", "'nut_1'"}, {"#5,", "'nut_1', 'rod-assembly_1'"}};
  for (const auto& [target, through] : cycles) {
    std::string cyclic = text;
    cyclic.replace(at + nut.size() - 5, 5, target);
    CHECK(errorOf(s.write("cyclic.stp", cyclic)) ==
          s.dir.string() + "/cyclic.stp: the product structure is cyclic: an assembly contains itself (through " +
              through + ")");
  }
  // Upper case and .step are the same format.
  CHECK(loadAssembly(s.write("AS1.STEP", text)).parts.size() == 18);
}

#if DISMANTLE_WITH_OCCT
namespace {

// An XCAF document to write test files from; OCCT's writers report to the default messenger's
// printers (stdout): none while it lives.
struct TestDocument {
  Message_SequenceOfPrinters savedPrinters = Message::DefaultMessenger()->Printers();
  Handle(TDocStd_Document) doc;
  Handle(XCAFDoc_ShapeTool) tool;
  TestDocument() {
    Message::DefaultMessenger()->ChangePrinters().Clear();
    XCAFApp_Application::GetApplication()->NewDocument("MDTV-XCAF", doc);
    tool = XCAFDoc_DocumentTool::ShapeTool(doc->Main());
  }
  ~TestDocument() {
    XCAFApp_Application::GetApplication()->Close(doc);
    Message::DefaultMessenger()->ChangePrinters() = savedPrinters;
  }
  TDF_Label add(const TopoDS_Shape& shape, const char* name) {
    const TDF_Label label = tool->AddShape(shape, false);
    TDataStd_Name::Set(label, name);
    return label;
  }
};

// A two-part IGES file written by OCCT: a 10×20×30 block and a pin (radius 4, height 25) standing
// on it, in BRep mode (MSBO entities), with names. OCCT 7.6 writes the block as a solid but the
// pin as three loose faces, so the reader must sew them.
std::string writeIges(const std::string& path) {
  TestDocument d;
  d.add(BRepPrimAPI_MakeBox(10, 20, 30).Shape(), "block");
  gp_Trsf up;
  up.SetTranslation(gp_Vec(5, 10, 30));
  d.add(BRepPrimAPI_MakeCylinder(4, 25).Shape().Moved(TopLoc_Location(up)), "pin");
  IGESCAFControl_Writer writer;
  writer.SetNameMode(true);
  Interface_Static::SetIVal("write.iges.brep.mode", 1);
  REQUIRE(writer.Transfer(d.doc));
  REQUIRE(writer.Write(path.c_str()));
  return path;
}

// A STEP assembly written by OCCT: a 40×40×5 plate ("base") and three instances of one pin
// (radius 2, height 10): "pin_a" standing at (10, 10, 5), an unnamed one at (30, 30, 5), and
// "pin_side" lying along -y at (20, 0, 20) (turned 90° about x).
std::string writeStepAssembly(const std::string& path) {
  TestDocument d;
  const TDF_Label plate = d.add(BRepPrimAPI_MakeBox(40, 40, 5).Shape(), "plate");
  const TDF_Label pin = d.add(BRepPrimAPI_MakeCylinder(2, 10).Shape(), "pin");
  const TDF_Label fixture = d.tool->NewShape();
  TDataStd_Name::Set(fixture, "fixture");
  auto place = [&](const TDF_Label& shape, const gp_Trsf& t, const char* name) {
    const TDF_Label c = d.tool->AddComponent(fixture, shape, TopLoc_Location(t));
    if (name) TDataStd_Name::Set(c, name);
  };
  gp_Trsf a, b, side;
  a.SetTranslation(gp_Vec(10, 10, 5));
  b.SetTranslation(gp_Vec(30, 30, 5));
  side.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(1, 0, 0)), M_PI / 2);
  side.SetTranslationPart(gp_Vec(20, 0, 20));
  place(plate, gp_Trsf(), "base");
  place(pin, a, "pin_a");
  place(pin, b, nullptr);
  place(pin, side, "pin_side");
  d.tool->UpdateAssemblies();
  STEPCAFControl_Writer writer;
  REQUIRE(writer.Transfer(d.doc, STEPControl_AsIs));
  REQUIRE(writer.Write(path.c_str()) == IFSelect_RetDone);
  return path;
}

}  // namespace

TEST_CASE("STEP: an assembly OCCT wrote reads back with its instances, names and placements") {
  Scratch s;
  const Assembly as = loadAssembly(writeStepAssembly((s.dir / "fixture.step").string()));
  CHECK(as.warnings.empty());
  REQUIRE(as.parts.size() == 4);
  // OCCT 7.6 writes the identity-placed instance without its name (NAUO id '1', which OCCT reads
  // back as the name) and the unnamed one as its label entry "=>[0:1:1:2]": both take the product's.
  CHECK(as.parts[0].name == "plate");
  CHECK(as.parts[1].name == "pin_a");
  CHECK(as.parts[2].name == "pin");  // the product's name for an unnamed instance
  CHECK(as.parts[3].name == "pin_side");
  CHECK(as.meshes.size() == 2);
  CHECK(as.groups.size() == 3);  // the plate, the upright pins, the lying pin
  CHECK(as.parts[1].group == as.parts[2].group);
  CHECK(as.parts[1].group != as.parts[3].group);
  CHECK((centre(as.partBox(0)) - Vec3(20, 20, 2.5)).norm() < 1e-9);
  CHECK((centre(as.partBox(1)) - Vec3(10, 10, 10)).norm() < 0.01);
  CHECK((centre(as.partBox(2)) - Vec3(30, 30, 10)).norm() < 0.01);
  CHECK((centre(as.partBox(3)) - Vec3(20, -5, 20)).norm() < 0.01);
  CHECK((as.parts[3].fileTranslation - Vec3(20, 0, 20)).norm() < 1e-9);
  CHECK(std::abs(as.parts[3].fileRotation(2, 1) - 1.0) < 1e-9);  // y -> z
  for (const Mesh& m : as.meshes) {
    CHECK(buildTopology(m).closedManifold());
    CHECK(signedVolume6(m) > 0);
  }
}

TEST_CASE("IGES: a file OCCT wrote reads back as its two parts, closed and outward") {
  Scratch s;
  const std::string iges = writeIges((s.dir / "fixture.igs").string());
  const Assembly as = loadAssembly(iges);
  CHECK(as.format == "iges");
  REQUIRE(as.parts.size() == 2);
  CHECK(as.parts[0].name == "block");
  CHECK(as.parts[1].name == "pin");
  CHECK(as.warnings.empty());
  const Aabb all = as.bbox;
  CHECK((all.lo - Vec3(0, 0, 0)).norm() < 1e-6);
  CHECK((all.hi - Vec3(10, 20, 55)).norm() < 0.05);
  const Aabb b = as.partBox(0), p = as.partBox(1);
  CHECK((b.hi - Vec3(10, 20, 30)).norm() < 1e-6);
  CHECK((centre(p) - Vec3(5, 10, 42.5)).norm() < 0.05);
  CHECK(as.shapeOf(0).triangleCount() == 12);
  for (const Mesh& m : as.meshes) {
    CHECK(buildTopology(m).closedManifold());
    CHECK(signedVolume6(m) > 0);
  }
  // Extension case and .iges do not matter; a cut copy is refused.
  const std::string text = readAll(iges);
  CHECK(loadAssembly(s.write("FIXTURE.IGES", text)).parts.size() == 2);
  CHECK(errorOf(s.write("cut.igs", text.substr(0, text.size() / 2))).find("IGES file is truncated") !=
        std::string::npos);
  CHECK(errorOf(s.write("step.iges", readAll(kStep))).find("says IGES") != std::string::npos);
}
#endif
