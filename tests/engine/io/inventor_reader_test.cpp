// Open Inventor and VRML through Coin: primitive shapes are triangulated, names and hierarchy
// transforms are kept, instances with equal rotation form one part group.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "engine/core/error.h"
#include "engine/io/inventor_reader.h"
#include "engine/io/load.h"
#include "temp_file_util.h"

using namespace dismantle;
namespace fs = std::filesystem;

namespace {

std::string writeTemp(const std::string& name, const std::string& text) {
  return test::writeTempFile("dismantle_iv", name, text);
}

// Signed volume of a closed mesh (divergence theorem): a cheap check that primitives are solids.
double volume(const Mesh& m) {
  double v = 0;
  for (const Tri& t : m.triangles) v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6.0;
  return v;
}

}  // namespace

TEST_CASE("every Inventor primitive and face-set kind becomes triangles") {
  const std::string path = writeTemp("shapes.iv", R"(#Inventor V2.1 ascii
Separator {
  DEF cube Separator { Cube { width 2 height 3 depth 4 } }
  DEF cylinder Separator { Translation { translation 10 0 0 } Cylinder { radius 1 height 2 } }
  DEF sphere Separator { Translation { translation 20 0 0 } Sphere { radius 1 } }
  DEF cone Separator { Translation { translation 30 0 0 } Cone { bottomRadius 1 height 2 } }
  DEF faces Separator {
    Coordinate3 { point [ 40 0 0, 41 0 0, 41 1 0, 40 1 0 ] }
    FaceSet { numVertices 4 }
  }
  DEF indexed Separator {
    Coordinate3 { point [ 50 0 0, 51 0 0, 50 1 0, 50 0 1 ] }
    IndexedFaceSet { coordIndex [ 0, 2, 1, -1, 0, 1, 3, -1, 0, 3, 2, -1, 1, 2, 3, -1 ] }
  }
  DEF strip Separator {
    Coordinate3 { point [ 60 0 0, 60 1 0, 61 0 0, 61 1 0, 62 0 0 ] }
    TriangleStripSet { numVertices 5 }
  }
  DEF quads Separator {
    Coordinate3 { point [ 70 0 0, 71 0 0, 72 0 0, 70 1 0, 71 1 0, 72 1 0 ] }
    QuadMesh { verticesPerRow 3 verticesPerColumn 2 }
  }
}
)");
  const Assembly as = loadAssembly(path);
  REQUIRE(as.parts.size() == 8);
  const std::vector<std::string> names = {"cube", "cylinder", "sphere", "cone", "faces", "indexed", "strip", "quads"};
  for (std::size_t i = 0; i < names.size(); ++i) {
    CAPTURE(names[i]);
    CHECK(as.parts[i].name == names[i]);
    CHECK(as.shapeOf(int(i)).triangleCount() > 0);
  }
  CHECK(as.shapeOf(0).triangleCount() == 12);
  CHECK(std::abs(volume(as.worldMesh(0))) == doctest::Approx(24.0));  // welded into a closed box
  CHECK(as.shapeOf(4).triangleCount() == 2);
  CHECK(as.shapeOf(5).triangleCount() == 4);
  CHECK(as.shapeOf(6).triangleCount() == 3);
  CHECK(as.shapeOf(7).triangleCount() == 4);
  CHECK(as.partBox(1).lo.x() == doctest::Approx(9.0));  // the hierarchy's translation applied
}

TEST_CASE("VRML 2: Transform hierarchy, DEF names, USEd instances group by rotation") {
  const std::string path = writeTemp("bolts.wrl", R"(#VRML V2.0 utf8
DEF base Transform { children [ Shape { geometry Box { size 10 1 10 } } ] }
DEF bolt_a Transform { translation 2 1 2 children [ DEF boltShape Shape { geometry Cylinder { radius 0.3 height 2 } } ] }
DEF bolt_b Transform { translation -2 1 2 children [ USE boltShape ] }
DEF bolt_turned Transform { translation 0 1 -2 rotation 1 0 0 1.5707963 children [ USE boltShape ] }
DEF ball Transform { translation 0 3 0 scale 2 2 2 children [ Shape { geometry Sphere { radius 0.5 } } ] }
DEF tip Transform { translation 4 3 0 children [ Shape { geometry Cone { bottomRadius 0.5 height 1 } } ] }
DEF mesh Transform { children [ Shape { geometry IndexedFaceSet {
  coord Coordinate { point [ 6 0 0, 7 0 0, 6 1 0, 6 0 1 ] }
  coordIndex [ 0 2 1 -1 0 1 3 -1 0 3 2 -1 1 2 3 -1 ] } } ] }
)");
  const Assembly as = loadAssembly(path);
  CHECK(as.format == "wrl");
  REQUIRE(as.parts.size() == 7);
  CHECK(as.parts[1].name == "bolt_a");
  CHECK(as.parts[3].name == "bolt_turned");
  CHECK(as.parts[1].group == as.parts[2].group);  // same shape, translation only
  CHECK(as.parts[3].group != as.parts[1].group);  // rotated
  CHECK(as.groups[as.parts[3].group].mesh == as.groups[as.parts[1].group].mesh);  // one distinct mesh
  CHECK(as.groups[as.parts[3].group].axesFromFile);
  CHECK(as.partBox(0).hi.x() == doctest::Approx(5.0));
  CHECK(as.partBox(4).hi.y() - as.partBox(4).lo.y() == doctest::Approx(2.0).epsilon(0.01));  // scaled sphere
  CHECK(as.partBox(6).lo.x() == doctest::Approx(6.0));
}

TEST_CASE("VRML 1.0 is read too") {
  const std::string path = writeTemp("v1.wrl", "#VRML V1.0 ascii\nSeparator { DEF a Separator { Cube {} } DEF b Separator { Translation { translation 3 0 0 } Cube {} } }\n");
  const Assembly as = loadAssembly(path);
  REQUIRE(as.parts.size() == 2);
  CHECK(as.groups.size() == 1);
  CHECK(as.parts[1].name == "b");
}

TEST_CASE("the triangle limit stops Coin's traversal") {
  const std::string path = writeTemp("fine.iv", "#Inventor V2.1 ascii\nSeparator { Complexity { value 1 } Sphere {} Cube {} }\n");
  LoadOptions small;
  small.maxTriangles = 100;
  CHECK_THROWS_WITH_AS(readInventorParts(path, small), doctest::Contains("more than 100 triangles"), InputError);
  CHECK(readInventorParts(path, {}).size() == 2);
}

TEST_CASE("shapes without triangles are ignored with a warning") {
  const std::string path = writeTemp("lines.iv", "#Inventor V2.1 ascii\nSeparator { Coordinate3 { point [0 0 0, 1 0 0] } LineSet {} Cube {} }\n");
  std::vector<std::string> warnings;
  CHECK(readInventorParts(path, {}, &warnings).size() == 1);
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0] == "1 shape(s) without triangles ignored");
}
