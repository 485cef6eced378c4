// Our OBJ parser: the statement forms it accepts, the errors it gives (with line numbers), its
// limits; and tinyobjloader (double-precision build) as the oracle on every OBJ in tests/data.
#include <doctest/doctest.h>

#include <tiny_obj_loader.h>

#include <filesystem>

#include "engine/core/error.h"
#include "engine/io/obj_reader.h"

using namespace dismantle;

namespace {

std::vector<RawPart> parse(const std::string& text, const LoadOptions& options = {}) {
  return parseObj(text, "t.obj", options);
}

Vec3 corner(const RawPart& p, std::size_t tri, int k) { return p.mesh.vertices[p.mesh.triangles[tri][k]]; }

}  // namespace

TEST_CASE("faces in v, v/vt, v//vn and v/vt/vn forms, negative indices, fan triangulation") {
  const auto parts = parse(
      "# a quad and a triangle\n"
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
      "vt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\n"
      "f 1/1 2/2 3/3 4/1   # a comment after a face\n"
      "f -4//1 -3//1 -2//1\n"
      "f 1/1/1 3/3/1 4/1/1\n");
  REQUIRE(parts.size() == 1);
  CHECK(parts[0].name == "t");  // faces before any o/g: named after the file
  REQUIRE(parts[0].mesh.triangleCount() == 4);
  CHECK(corner(parts[0], 1, 0) == Vec3(0, 0, 0));  // fan: (1,2,3), (1,3,4)
  CHECK(corner(parts[0], 1, 1) == Vec3(1, 1, 0));
  CHECK(corner(parts[0], 1, 2) == Vec3(0, 1, 0));
  CHECK(corner(parts[0], 2, 0) == Vec3(0, 0, 0));  // -4 = first vertex
  CHECK(parts[0].mesh.vertices.size() == 4);       // shared vertices stay shared
}

TEST_CASE("each o is a part, g only when the file has no o, exact %.17g coordinates") {
  const auto parts = parse(
      "o first part\nv 0.10000000000000001 0 0\nv 1 0 0\nv 0 1 0\ng material_a\nf 1 2 3\n"
      "o second\nv 0 0 5\nf 1 2 4\nf 2 3 4\n");
  REQUIRE(parts.size() == 2);
  CHECK(parts[0].name == "first part");
  CHECK(parts[1].name == "second");
  CHECK(parts[1].mesh.triangleCount() == 2);
  CHECK(parts[1].mesh.vertices.size() == 4);  // every part gets its own copy of shared vertices
  CHECK(parts[0].mesh.vertices[0].x() == 0.1);
  CHECK(parts[0].precision < 1e-15);
  const auto groups = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\ng a\nf 1 2 3\ng\ng b\nf 3 2 1\n");
  REQUIRE(groups.size() == 2);
  CHECK(groups[0].name == "a");
  CHECK(groups[1].name == "b");
}

TEST_CASE("the stored precision is read from the digits the writer kept") {
  CHECK(parse("v 178 67.5 50\nv 178.704 64.9502 1\nv 0 0 0\nf 1 2 3\n")[0].precision == doctest::Approx(5e-6));
  CHECK(parse("v 1 2 3\nv 4 5 6\nv 0 0 1\nf 1 2 3\n")[0].precision == 0.0);  // integers are exact
}

TEST_CASE("line continuation, CRLF, vertex colours and ignored statements") {
  const auto parts = parse("mtllib x.mtl\r\nv 0 0 0 1 0 0\r\nv 1 0 0\r\nv 0 \\\n 1 0\r\nusemtl red\r\ns off\r\nf 1 2 \\\n3\r\n");
  REQUIRE(parts.size() == 1);
  CHECK(parts[0].mesh.triangleCount() == 1);
  CHECK(corner(parts[0], 0, 2) == Vec3(0, 1, 0));
}

TEST_CASE("malformed input gives the file, the line and the problem") {
  auto fails = [](const std::string& text, const std::string& what) {
    CAPTURE(text);
    CHECK_THROWS_WITH_AS(parse(text), doctest::Contains(what.c_str()), InputError);
  };
  fails("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "t.obj: line 4: vertex index 9 is out of range");
  fails("v 0 0 0\nv 1 0 0\nf 1 2 0\n", "line 3: vertex index 0 is invalid");
  fails("v 0 0 0\nf -2 1 1\n", "line 2: vertex index -2 refers before the first vertex");
  fails("v 0 0 0\nv 1 x 0\n", "line 2: 'x' is not a number");
  fails("v 0 nan 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "line 1: vertex has a non-finite coordinate");
  fails("v 0 0 inf\n", "line 1: vertex has a non-finite coordinate");
  fails("v 0 0\n", "line 1: a vertex needs 3 coordinates");
  fails("v 0 0 0\nv 1 0 0\nf 1 2\n", "line 3: a face needs at least 3 vertices");
  fails("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/a 2 3\n", "line 4: 'a' is not a texture coordinate index");
  fails("v 0 0 0\nv 1 0 0\nv 0 1 0\n", "no faces found");
  fails("hello world\nthis is not\nan obj file\nv 0 0 0\n", "does not look like an OBJ file (line 1: unknown statement 'hello')");
}

TEST_CASE("limits are enforced from a counting pass, before the mesh is built") {
  std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  for (int i = 0; i < 50; ++i) text += "o p" + std::to_string(i) + "\nf 1 2 3\n";
  LoadOptions small;
  small.maxTriangles = 49;
  CHECK_THROWS_WITH_AS(parse(text, small), doctest::Contains("50 faces exceed the limit of 49 triangles"), InputError);
  small.maxTriangles = 1000;
  small.maxParts = 10;
  CHECK_THROWS_WITH_AS(parse(text, small), doctest::Contains("50 parts exceed the limit of 10"), InputError);
  CHECK(parse(text).size() == 50);
  // A quad counts once in the first pass but gives two triangles.
  LoadOptions two;
  two.maxTriangles = 1;
  CHECK_THROWS_WITH_AS(parse("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n", two), doctest::Contains("line 5"), InputError);
}

TEST_CASE("binary content is refused before parsing") {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string path = (dir / "dismantle_obj_reader_binary.obj").string();
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    const unsigned char junk[] = {0x7f, 'E', 'L', 'F', 0, 1, 2, 3, 0xff, 0xfe};
    std::fwrite(junk, 1, sizeof junk, f);
    std::fclose(f);
  }
  CHECK_THROWS_WITH_AS(readObjParts(path, {}), doctest::Contains("not a text file"), InputError);
  std::filesystem::remove(path);
}

// Oracle: tinyobjloader_double (Debian also ships a float build, which loses digits) reads the same.
TEST_CASE("agrees with tinyobjloader on every OBJ in tests/data") {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(DISMANTLE_TEST_DATA))
    if (e.path().extension() == ".obj") files.push_back(e.path().string());
  REQUIRE(files.size() >= 10);
  static_assert(sizeof(tinyobj::real_t) == sizeof(double), "the oracle must read doubles");
  for (const std::string& file : files) {
    CAPTURE(file);
    const auto ours = readObjParts(file, {});
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    REQUIRE(reader.ParseFromFile(file, config));
    const auto& attrib = reader.GetAttrib();
    std::vector<Vec3> theirs;
    std::size_t theirParts = 0;
    for (const auto& s : reader.GetShapes()) {
      if (s.mesh.indices.empty()) continue;
      ++theirParts;
      for (const auto& idx : s.mesh.indices)
        theirs.emplace_back(attrib.vertices[3 * idx.vertex_index], attrib.vertices[3 * idx.vertex_index + 1],
                            attrib.vertices[3 * idx.vertex_index + 2]);
    }
    std::vector<Vec3> mine;
    for (const RawPart& p : ours)
      for (const Tri& t : p.mesh.triangles)
        for (int k = 0; k < 3; ++k) mine.push_back(p.mesh.vertices[t[k]]);
    CHECK(ours.size() == theirParts);
    REQUIRE(mine.size() == theirs.size());
    // tinyobjloader's own number parser is not correctly rounded (off by an ulp or two); ours is
    // std::from_chars, which is: compare relative to the magnitude.
    double worst = 0;
    for (std::size_t i = 0; i < mine.size(); ++i)
      worst = std::max(worst, (mine[i] - theirs[i]).cwiseAbs().maxCoeff() / std::max(1.0, theirs[i].cwiseAbs().maxCoeff()));
    CHECK(worst <= 1e-15);
  }
}
