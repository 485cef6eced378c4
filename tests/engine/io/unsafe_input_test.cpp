// Inputs a library would trust blindly (issue 15): each is refused with an InputError naming the
// file and the problem, before Coin reads past an array. Without the checks these crash
// (tests/data/fuzz_regressions) or silently make triangles out of foreign memory.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "engine/core/error.h"
#include "engine/io/child_reader.h"
#include "engine/io/inventor_reader.h"
#include "engine/io/load.h"
#include "temp_file_util.h"

using namespace dismantle;
namespace fs = std::filesystem;

namespace {

const std::string kRegressions = std::string(DISMANTLE_TEST_DATA) + "/fuzz_regressions";

std::string writeTemp(const std::string& name, const std::string& text) {
  return test::writeTempFile("dismantle_unsafe", name, text);
}

// The InputError's problem; fails the test when the file loads.
std::string refusal(const std::string& path) {
  try {
    loadAssembly(path);
  } catch (const InputError& e) {
    CHECK(e.file() == path);
    return e.problem();
  }
  FAIL("loaded without an error: " << path);
  return {};
}

std::string inventor(const std::string& body) { return "#Inventor V2.1 ascii\nSeparator {\n" + body + "\n}\n"; }
const char* kSquare = "Coordinate3 { point [ 0 0 0, 1 0 0, 1 1 0, 0 1 0 ] }\n";

}  // namespace

TEST_CASE("the mutated triangle strip that crashed Coin is refused with the index named") {
  const std::string problem = refusal(kRegressions + "/inventor_strip_index_past_coordinates.iv");
  CHECK(problem.find("IndexedTriangleStripSet") != std::string::npos);
  CHECK(problem.find("coordIndex[11] = 29999 is past its 8 coordinates") != std::string::npos);
}

TEST_CASE("every file in fuzz_regressions is an InputError, never a crash") {
  int files = 0;
  for (const auto& entry : fs::directory_iterator(kRegressions)) {
    if (entry.path().filename() == "SOURCE.txt") continue;
#if defined(__SANITIZE_ADDRESS__)
    // ASan's operator new aborts on an absurd size where a plain build throws (SOURCE.txt).
    if (entry.path().filename().string().find("absurd_count") != std::string::npos) continue;
#endif
    ++files;
    CAPTURE(entry.path().string());
    // Crash-proof: some of these make Coin's own parser fault, which no check can prevent.
    CHECK_THROWS_AS(loadAssemblyCrashProof(entry.path().string()), InputError);
  }
  CHECK(files >= 1);
}

TEST_CASE("indexed shapes: indices past or before the coordinates") {
  CHECK(refusal(writeTemp("face.iv", inventor(std::string(kSquare) + "IndexedFaceSet { coordIndex [ 0, 1, 2, 100000, -1 ] }")))
            .find("IndexedFaceSet: coordIndex[3] = 100000 is past its 4 coordinates") != std::string::npos);
  CHECK(refusal(writeTemp("neg.iv", inventor(std::string(kSquare) + "IndexedFaceSet { coordIndex [ 0, 1, -7, -1 ] }")))
            .find("coordIndex[2] = -7 is negative") != std::string::npos);
  // The array Coin uses is the vertexProperty's when it has one, not the state's.
  CHECK(refusal(writeTemp("vp.iv", inventor(std::string(kSquare) +
                                             "IndexedFaceSet { vertexProperty VertexProperty { vertex [ 0 0 0, 1 0 0, 1 1 0 ] }"
                                             " coordIndex [ 0, 1, 2, 3, -1 ] }")))
            .find("coordIndex[3] = 3 is past its 3 coordinates") != std::string::npos);
}

TEST_CASE("non-indexed shapes: vertex counts and start indices past the coordinates") {
  CHECK(refusal(writeTemp("fs.iv", inventor(std::string(kSquare) + "FaceSet { numVertices [ 3, 3 ] }")))
            .find("FaceSet: uses coordinates 0 to 5 of its 4 coordinates") != std::string::npos);
  CHECK(refusal(writeTemp("start.iv", inventor(std::string(kSquare) + "TriangleStripSet { startIndex 2 numVertices [ 4 ] }")))
            .find("uses coordinates 2 to 5 of its 4") != std::string::npos);
  CHECK(refusal(writeTemp("qm.iv", inventor(std::string(kSquare) + "QuadMesh { verticesPerColumn 2 verticesPerRow 9 }")))
            .find("QuadMesh: uses coordinates 0 to 17 of its 4") != std::string::npos);
  CHECK(refusal(writeTemp("negcount.iv", inventor(std::string(kSquare) + "FaceSet { numVertices [ -5 ] }")))
            .find("numVertices[0] = -5 is negative") != std::string::npos);
  // Faces and strips of fewer than 3 vertices: Coin faults (FaceSet) or never ends (TriangleStripSet).
  CHECK(refusal(writeTemp("two.iv", inventor(std::string(kSquare) + "FaceSet { numVertices [ 2 ] }")))
            .find("numVertices[0] = 2 is fewer than 3 vertices") != std::string::npos);
  CHECK(refusal(writeTemp("strip1.iv", inventor(std::string(kSquare) + "TriangleStripSet { numVertices [ 3, 1 ] }")))
            .find("numVertices[1] = 1 is fewer than 3 vertices") != std::string::npos);
  CHECK(refusal(writeTemp("rest.iv", inventor(std::string(kSquare) + "FaceSet { numVertices [ 3, -1 ] }")))
            .find("not the only entry") != std::string::npos);
  CHECK(refusal(writeTemp("rest2.iv", inventor(std::string(kSquare) + "FaceSet { startIndex 2 numVertices [ -1 ] }")))
            .find("numVertices -1 leaves 2 coordinates, fewer than 3") != std::string::npos);
}

TEST_CASE("normals and colours selected by index must exist") {
  const std::string normals = "Normal { vector [ 0 0 1, 0 0 1 ] }\nNormalBinding { value PER_VERTEX_INDEXED }\n";
  CHECK(refusal(writeTemp("ni.iv", inventor(std::string(kSquare) + normals +
                                             "IndexedFaceSet { coordIndex [ 0, 1, 2, -1 ] normalIndex [ 0, 1, 5, -1 ] }")))
            .find("normalIndex[2] = 5 is past its 2 normals") != std::string::npos);
  // No normalIndex: coordIndex selects the normals too.
  CHECK(refusal(writeTemp("ci.iv", inventor(std::string(kSquare) + normals + "IndexedFaceSet { coordIndex [ 0, 1, 2, -1 ] }")))
            .find("coordIndex[2] = 2 is past its 2 normals") != std::string::npos);
  const std::string colours = "Material { diffuseColor [ 1 0 0, 0 1 0 ] }\nMaterialBinding { value PER_VERTEX_INDEXED }\n";
  CHECK(refusal(writeTemp("mi.iv", inventor(std::string(kSquare) + colours +
                                             "IndexedFaceSet { coordIndex [ 0, 1, 2, -1 ] materialIndex [ 0, 1, 9, -1 ] }")))
            .find("materialIndex[2] = 9 is past its 2 colours") != std::string::npos);
}

// Coin's text parser refuses "nan" and "inf" and reads 1e39 as 0, but 1e30 passes (and a binary
// file holds any bit pattern, NaN included).
TEST_CASE("an indexed per-face or per-part binding needs its own index, long enough") {
  // Coin reads the missing index array: a null dereference (tests/data/fuzz_regressions).
  CHECK(refusal(kRegressions + "/inventor_strip_material_per_face_indexed.iv")
            .find("IndexedTriangleStripSet: its colours are bound per face, indexed, but materialIndex is empty") != std::string::npos);
  const std::string perFace = "Normal { vector [ 0 0 1 ] }\nNormalBinding { value PER_FACE_INDEXED }\n";
  CHECK(refusal(writeTemp("pf.iv", inventor(std::string(kSquare) + perFace + "IndexedFaceSet { coordIndex [ 0, 1, 2, -1, 0, 2, 3, -1 ] }")))
            .find("IndexedFaceSet: its normals are bound per face, indexed, but normalIndex is empty") != std::string::npos);
  CHECK(refusal(writeTemp("short.iv", inventor(std::string(kSquare) + perFace +
                                                "IndexedFaceSet { coordIndex [ 0, 1, 2, -1, 0, 2, 3, -1 ] normalIndex [ 0 ] }")))
            .find("normalIndex has 1 entries where Coin reads 2") != std::string::npos);
  // Given in full, it loads.
  CHECK_NOTHROW(loadAssembly(writeTemp("pf_ok.iv", inventor(std::string(kSquare) + perFace +
                                                             "IndexedFaceSet { coordIndex [ 0, 1, 2, -1, 0, 2, 3, -1 ] normalIndex [ 0, 0 ] }"))));
}

TEST_CASE("non-finite coordinates, sizes and transforms are refused") {
  CHECK(refusal(writeTemp("nan.iv", inventor("Coordinate3 { point [ 0 0 0, 1 0 0, 1e30 1 0 ] }\nIndexedFaceSet { coordIndex [ 0, 1, 2, -1 ] }")))
            .find("coordinate 2 is not a finite point within ±1e12") != std::string::npos);
  CHECK(refusal(writeTemp("cube.iv", inventor("Cube { width 1e30 }"))).find("absurd sizes") != std::string::npos);
  CHECK(refusal(writeTemp("matrix.iv", inventor("Scale { scaleFactor 1e38 1 1 }\nScale { scaleFactor 1e38 1 1 }\nCube { }")))
            .find("transformation is not finite") != std::string::npos);
}

TEST_CASE("VRML 2 indexed faces are checked against their own coordinate node") {
  const std::string path = writeTemp("v2.wrl", R"(#VRML V2.0 utf8
Shape { geometry IndexedFaceSet {
  coord Coordinate { point [ 0 0 0, 1 0 0, 1 1 0 ] }
  coordIndex [ 0, 1, 2, -1, 0, 2, 40000, -1 ] } }
)");
  CHECK(refusal(path).find("coordIndex[6] = 40000 is past its 3 coordinates") != std::string::npos);
}

TEST_CASE("valid indexed and non-indexed shapes still load") {
  const Assembly as = loadAssembly(writeTemp("ok.iv", inventor(std::string(kSquare) +
                                                                "IndexedFaceSet { coordIndex [ 0, 1, 2, -1, 0, 2, 3, -1 ] }\n"
                                                                "FaceSet { numVertices [ 3 ] }\nTriangleStripSet { numVertices [ -1 ] }\nQuadMesh { verticesPerColumn 2 verticesPerRow 2 }")));
  CHECK(as.parts.size() >= 1);
}
