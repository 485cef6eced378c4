// The view's up axis for every model we ship or test with (issue 5): each comes up the way it
// is meant to stand — the Inventor vise and engine on their base (+Y, not on the end of the bar or
// the flywheel), the CAD-derived glTF files (+Z coordinates written unchanged) on their base
// plate, our samples (+Z) upright. Chosen by looking at each model's renders, both ways.
#include "ui/workbench/up_axis.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "engine/io/load.h"
#include "ui/render/camera.h"
#include "ui_test_util.h"

using namespace dismantle;
using dismantle::ui::UpAxis;

namespace {
struct Expected {
  std::string path;
  UpAxis up;
};

const std::vector<Expected>& expectedUp() {
  static const std::vector<Expected> table = {
      {DISMANTLE_TEST_DATA "/iv_vise/vise.iv", UpAxis::Y},
      {DISMANTLE_TEST_DATA "/iv_vise/derived/vise_ascii.iv", UpAxis::Y},
      {DISMANTLE_TEST_DATA "/iv_vise/derived/vise.obj", UpAxis::Y},  // header: converted from vise.iv
      {DISMANTLE_TEST_DATA "/iv_simpleEngine/simpleEngine.iv", UpAxis::Y},
      {DISMANTLE_TEST_DATA "/iv_simpleEngine/derived/simpleEngine_ascii.iv", UpAxis::Y},
      {DISMANTLE_TEST_DATA "/iv_simpleEngine/derived/simpleEngine.obj", UpAxis::Y},
      {DISMANTLE_TEST_DATA "/gltf_2CylinderEngine/2CylinderEngine.gltf", UpAxis::Y},  // its camera is +Y up
      {DISMANTLE_TEST_DATA "/obj_asap_beam_assembly/config.json", UpAxis::Z},         // ASAP simulates Z-up
      {DISMANTLE_TEST_DATA "/obj_asap_beam_assembly/derived/beam_assembly_from_viz_data.glb", UpAxis::Z},
      {DISMANTLE_TEST_DATA "/step_as1-oc-214/derived/as1-oc-214.glb", UpAxis::Z},  // base plate below
      {DISMANTLE_TEST_DATA "/step_as1-oc-214/derived/as1-oc-214.obj", UpAxis::Z},
      {DISMANTLE_TEST_DATA "/brep_mal_nut_rod_screw/derived/mal_assembly.obj", UpAxis::Z},  // bar flat, screw up
      {DISMANTLE_SOURCE_DIR "/samples/press.obj", UpAxis::Z},
      {DISMANTLE_SOURCE_DIR "/samples/blocks_3x2x2.obj", UpAxis::Z},
      {DISMANTLE_SOURCE_DIR "/samples/blocks_3x3x2.obj", UpAxis::Z},
      {DISMANTLE_SOURCE_DIR "/samples/blocks_64x1x1.obj", UpAxis::Z},
      {DISMANTLE_SOURCE_DIR "/samples/crate.obj", UpAxis::Z},
      {DISMANTLE_SOURCE_DIR "/samples/dual_bolts.obj", UpAxis::Z},
      {DISMANTLE_SOURCE_DIR "/samples/fused_pair.obj", UpAxis::Z},
      {DISMANTLE_SOURCE_DIR "/samples/heavy_part.obj", UpAxis::Z},
      {DISMANTLE_SOURCE_DIR "/samples/rocker_cover.obj", UpAxis::Z},  // head plate at the bottom
      {DISMANTLE_SOURCE_DIR "/samples/separator_stacks.obj", UpAxis::Z},  // open tray, wall upright
      {DISMANTLE_SOURCE_DIR "/samples/synthetic_engine.obj", UpAxis::Z},
      {DISMANTLE_SOURCE_DIR "/samples/threaded_bolt.obj", UpAxis::Z},
      {DISMANTLE_SOURCE_DIR "/samples/trapped_key.obj", UpAxis::Z},  // fused_pair's frame, floor below
      {DISMANTLE_SOURCE_DIR "/samples/wheel.obj", UpAxis::Z},
  };
  return table;
}
}  // namespace

TEST_CASE("every test model and sample comes up the natural way") {
  for (const Expected& e : expectedUp()) {
    CAPTURE(e.path);
    const Assembly as = loadAssembly(e.path);
    CHECK(std::string(ui::upAxisName(ui::upAxisFor(as))) == ui::upAxisName(e.up));
  }
}

TEST_CASE("every sample in samples/ has an expected up axis") {
  // A new sample must be looked at and added to the table above.
  std::vector<std::string> missing;
  for (const auto& f : std::filesystem::directory_iterator(DISMANTLE_SOURCE_DIR "/samples")) {
    if (f.path().extension() != ".obj") continue;
    bool listed = false;
    for (const Expected& e : expectedUp()) listed |= std::filesystem::path(e.path).filename() == f.path().filename();
    if (!listed) missing.push_back(f.path().filename().string());
  }
  CHECK_MESSAGE(missing.empty(), "no expected up axis for " << missing.size() << " sample(s), first: "
                                                            << (missing.empty() ? "" : missing.front()));
}

TEST_CASE("an OBJ header naming a Y-up source or exporter keeps +Y, the geometry decides otherwise") {
  CHECK(ui::objHeaderSaysYUp("# converted from vise.iv with Coin 4\n"));
  CHECK(ui::objHeaderSaysYUp("# Blender v2.93.1 OBJ File: ''\n# www.blender.org\n"));
  CHECK(ui::objHeaderSaysYUp("# exported from a VRML scene\n"));
  CHECK_FALSE(ui::objHeaderSaysYUp("# dismantle export: 23 parts\n"));
  CHECK_FALSE(ui::objHeaderSaysYUp("# converted from as1-oc-214.stp with OCCT 7.6 BRepMesh\n"));
  // The same geometry with and without the Inventor header.
  const std::string plain = testOutput("up_plain.obj"), hinted = testOutput("up_hinted.obj");
  const std::string body = "# dismantle export: 1 parts\n";
  const std::string cube =
      "o box\nv 0 0 0\nv 4 0 0\nv 4 2 0\nv 0 2 0\nv 0 0 1\nv 4 0 1\nv 4 2 1\nv 0 2 1\n"
      "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
  writeFileForTest(plain, body + cube);
  writeFileForTest(hinted, "# converted from box.iv with Coin 4\n" + cube);
  CHECK(ui::upAxisFor(loadAssembly(plain)) == UpAxis::Z);
  CHECK(ui::upAxisFor(loadAssembly(hinted)) == UpAxis::Y);
}

TEST_CASE("base fraction: a slab lying flat rests on all of its footprint, on its edge on a sliver") {
  const std::string path = testOutput("up_slab.obj");
  // 10 × 6 × 1 slab, flat along z.
  writeFileForTest(path,
                   "o slab\nv 0 0 0\nv 10 0 0\nv 10 6 0\nv 0 6 0\nv 0 0 1\nv 10 0 1\nv 10 6 1\nv 0 6 1\n"
                   "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 "
                   "5\nf 4 5 8\n");
  const Assembly as = loadAssembly(path);
  CHECK(ui::baseFraction(as, 2) == doctest::Approx(1.0));
  CHECK(ui::baseFraction(as, 1) == doctest::Approx(1.0));  // its side face covers its side footprint
  CHECK(ui::restingArea(as, 2) == doctest::Approx(60.0));
  CHECK(ui::restingArea(as, 1) == doctest::Approx(10.0));
}
