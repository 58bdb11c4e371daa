// Readers on small in-memory files: OBJ groups, polygons, index forms; OFF; STL ASCII and
// binary (including a binary file whose header starts with "solid").
#include <catch2/catch.hpp>

#include <cstring>
#include <string>

#include "symhex/core/error.h"
#include "symhex/io/read_assembly.h"
#include "symhex/io/validate_assembly.h"

using namespace symhex;

namespace {

// A unit cube as 6 quads, 1-based, outward.
const char* kCubeQuads =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";

std::string binary_stl(const std::string& header, const std::vector<std::array<float, 9>>& tris, int announced = -1) {
  std::string b(80, ' ');
  std::memcpy(b.data(), header.data(), std::min<std::size_t>(header.size(), 80));
  std::uint32_t n = announced < 0 ? static_cast<std::uint32_t>(tris.size()) : static_cast<std::uint32_t>(announced);
  b.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : tris) {
    float rec[12] = {0, 0, 0};
    for (int k = 0; k < 9; ++k) rec[3 + k] = t[k];
    b.append(reinterpret_cast<const char*>(rec), sizeof rec);
    b.append(2, '\0');
  }
  return b;
}

// The tetrahedron (0,0,0) (1,0,0) (0,1,0) (0,0,1), outward, as a soup.
std::vector<std::array<float, 9>> tet_soup() {
  return {{0, 0, 0, 0, 1, 0, 1, 0, 0}, {0, 0, 0, 1, 0, 0, 0, 0, 1}, {1, 0, 0, 0, 1, 0, 0, 0, 1}, {0, 0, 0, 0, 0, 1, 0, 1, 0}};
}

}  // namespace

TEST_CASE("OBJ quads are fan-triangulated, one component named after the file stem", "[io]") {
  auto cs = read_obj(kCubeQuads, "cube.obj", "cube");
  REQUIRE(cs.size() == 1);
  CHECK(cs[0].name == "cube");
  CHECK(cs[0].mesh.triangles.size() == 12);
  CHECK(cs[0].mesh.vertices.size() == 8);
  CHECK(cs[0].mesh.volume() == Approx(1.0).epsilon(1e-12));
  CHECK(cs[0].triangle_lines.front() == 9);
  CHECK(cs[0].triangle_lines.back() == 14);
}

TEST_CASE("OBJ groups are components, vertices are global, v/vt/vn and negative indices", "[io]") {
  const std::string text =
      "mtllib x.mtl\n"
      "o first\n"
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvt 0 0\nvn 0 0 1\n"
      "usemtl steel\ns off\n"
      "f 1/1/1 3/1/1 2/1/1\nf 1//1 2//1 4//1\nf -3 -2 -1\nf 1/1 4/1 3/1\n"
      "o second\n"
      "v 2 0 0\nv 3 0 0\nv 2 1 0\nv 2 0 1\n"
      "g second_surface\n"  // `g` directly after `o`: the same object
      "f 5 7 6\nf 5 6 8\nf 6 7 8\nf 5 8 7\n";
  auto cs = read_obj(text, "a.obj", "a");
  REQUIRE(cs.size() == 2);
  CHECK(cs[0].name == "first");
  CHECK(cs[1].name == "second");
  for (const auto& c : cs) {
    CHECK(c.mesh.triangles.size() == 4);
    CHECK(c.mesh.vertices.size() == 4);
    CHECK(c.mesh.volume() == Approx(1.0 / 6.0));
  }
  CHECK(cs[1].first_line == 15);
  CHECK(cs[1].mesh.vertices[0].x == 2.0);
}

TEST_CASE("OBJ errors name file, line, component and face", "[io]") {
  CHECK_THROWS_WITH(read_obj("o hub\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 5\n", "bracket.obj", "bracket"),
                    "bracket.obj:6: component 'hub': face 1 references vertex 5, only 3 defined");
  CHECK_THROWS_WITH(read_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -4 1 2\n", "b.obj", "b"),
                    "b.obj:4: component 'b': face 0 references vertex -4 (relative), only 3 defined");
  CHECK_THROWS_WITH(read_obj("v 0 0 0\nv 1 0 0\nf 1 2\n", "c.obj", "c"),
                    "c.obj:3: component 'c': face 0 has 2 vertices, needs 3");
  CHECK_THROWS_WITH(read_obj("v 0 0 zero\n", "d.obj", "d"), "d.obj:1: malformed vertex coordinate 'zero'");
  CHECK_THROWS_WITH(read_obj("v 0 0 inf\n", "e.obj", "e"), "e.obj:1: vertex 1 has a non-finite coordinate");
  CHECK_THROWS_WITH(read_obj("v 0 0 0\n", "f.obj", "f"), "f.obj: no faces");
}

TEST_CASE("OFF with comments, polygons and colours", "[io]") {
  const std::string text =
      "OFF\n# cube\n8 6 12\n"
      "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
      "4 0 3 2 1\n4 4 5 6 7 255 0 0\n4 0 1 5 4\n4 1 2 6 5\n\n4 2 3 7 6\n4 3 0 4 7\n";
  auto cs = read_off(text, "cube.off", "cube");
  REQUIRE(cs.size() == 1);
  CHECK(cs[0].mesh.triangles.size() == 12);
  CHECK(cs[0].mesh.volume() == Approx(1.0));
  CHECK_THROWS_WITH(read_off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", "t.off", "t"),
                    "t.off:6: component 't': face 0 references vertex 7, only 3 defined");
  CHECK_THROWS_WITH(read_off("OFF\n4 1 0\n0 0 0\n1 0 0\n", "u.off", "u"),
                    Catch::Contains("truncated: 4 vertices announced, file ends after 2"));
}

TEST_CASE("ASCII STL: several solids are several components, welded, named from the solid", "[io]") {
  std::string text;
  for (const char* name : {"left", "right"}) {
    text += std::string("solid ") + name + "\n";
    for (const auto& t : tet_soup()) {
      text += "  facet normal 0 0 0\n    outer loop\n";
      for (int k = 0; k < 3; ++k)
        text += "      vertex " + std::to_string(t[3 * k] + (name[0] == 'r' ? 5 : 0)) + " " +
                std::to_string(t[3 * k + 1]) + " " + std::to_string(t[3 * k + 2]) + "\n";
      text += "    endloop\n  endfacet\n";
    }
    text += std::string("endsolid ") + name + "\n";
  }
  auto cs = read_stl(text, "pair.stl", "pair");
  REQUIRE(cs.size() == 2);
  CHECK(cs[0].name == "left");
  CHECK(cs[1].name == "right");
  CHECK(cs[1].mesh.vertices.size() == 4);  // 12 soup corners welded to 4
  CHECK(cs[1].mesh.volume() == Approx(1.0 / 6.0));
  CHECK(cs[0].triangle_lines[1] == 9);
  // One solid: the file stem names it (exporters write "Created by ..." there).
  auto one = read_stl("solid Created by someone\n" + text.substr(text.find('\n') + 1, text.find("endsolid") - text.find('\n') - 1) +
                          "endsolid\n",
                      "part.stl", "part");
  REQUIRE(one.size() == 1);
  CHECK(one[0].name == "part");
}

TEST_CASE("binary STL, also with a header starting with 'solid', count mismatch is an error", "[io]") {
  for (const std::string header : {"binary", "solid but binary (SolidWorks writes this)"}) {
    auto cs = read_stl(binary_stl(header, tet_soup()), "tet.stl", "tet");
    REQUIRE(cs.size() == 1);
    CHECK(cs[0].name == "tet");
    CHECK(cs[0].mesh.vertices.size() == 4);
    CHECK(cs[0].mesh.triangles.size() == 4);
    CHECK(cs[0].mesh.volume() == Approx(1.0 / 6.0));
    CHECK(cs[0].triangle_lines.empty());
  }
  CHECK_THROWS_WITH(read_stl(binary_stl("solid x", tet_soup(), 5), "c.stl", "c"),
                    "c.stl: binary STL header announces 5 triangles (334 bytes) but the file has 284 bytes");
  auto nan_soup = tet_soup();
  nan_soup[2][4] = std::numeric_limits<float>::quiet_NaN();
  CHECK_THROWS_WITH(read_stl(binary_stl("x", nan_soup), "n.stl", "n"), "n.stl: triangle 2 has a non-finite coordinate");
}

TEST_CASE("read_assembly: one component per file, duplicate names disambiguated", "[io]") {
  const std::string d = std::string(SYMHEX_SOURCE_DIR) + "/tests/data/bad/";
  Assembly a = read_assembly({d + "inside_out.off", d + "inside_out.off", d + "open.off"});
  REQUIRE(a.components.size() == 3);
  CHECK(a.components[0].name == "inside_out");
  CHECK(a.components[1].name == "inside_out_2");
  CHECK(a.components[2].name == "open");
  CHECK(a.components[2].source == d + "open.off");
  CHECK(a.triangle_count() == 11);
  CHECK_THROWS_WITH(read_assembly({d + "open.off", d + "does_not_exist.stl"}),
                    d + "does_not_exist.stl: cannot open: No such file or directory");
}

TEST_CASE("validate_assembly names component and element, repair fixes orientation", "[io]") {
  const std::string d = std::string(SYMHEX_SOURCE_DIR) + "/tests/data/bad/";
  Assembly a = read_assembly({d + "inconsistent.off"});
  CHECK_THROWS_WITH(validate_assembly(a), d + "inconsistent.off:8: component 'inconsistent': inconsistent "
                                              "orientation: triangles 0 and 2 run edge (1, 2) in the same "
                                              "direction (3 such edges)");
  ValidateOptions repair;
  repair.repair = true;
  ValidateResult r = validate_assembly(a, repair);
  REQUIRE(r.repairs().size() == 1);
  CHECK(r.repairs()[0] == "component 'inconsistent': re-oriented 1 triangle to agree with their neighbours");
  CHECK(a.components[0].mesh.volume() == Approx(1.0 / 6.0));

  Assembly b = read_assembly({d + "inside_out.off"});
  r = validate_assembly(b, repair);
  CHECK(r.components[0].repairs == std::vector<std::string>{"reversed all 4 triangles (the part was inside-out)"});
  CHECK(b.components[0].mesh.volume() == Approx(1.0 / 6.0));

  Assembly c = read_assembly({d + "near_duplicate.obj"});
  r = validate_assembly(c, repair);
  REQUIRE(r.components[0].repairs.size() == 1);
  CHECK_THAT(r.components[0].repairs[0], Catch::StartsWith("welded 1 vertex closer than 1.73e-06"));
  CHECK(c.components[0].mesh.vertices.size() == 4);

  // Self-intersection can be switched off.
  Assembly s = read_assembly({d + "self_intersecting.obj"});
  ValidateOptions fast;
  fast.check_self_intersection = false;
  CHECK_NOTHROW(validate_assembly(s, fast));
  CHECK_THROWS_WITH(validate_assembly(s), Catch::Contains("self-intersects: triangles"));
}

TEST_CASE("validate_assembly finds exactly collinear triangles and repair removes them", "[io]") {
  // A cube whose bottom face has an extra vertex on an edge midpoint, giving a zero-area sliver.
  const std::string text =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\nv 0.5 0 0\n"
      "f 1 4 3\nf 1 3 9\nf 9 3 2\nf 1 9 2\n"  // the last one is the sliver on edge 1-2
      "f 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
  Assembly a;
  a.components = read_obj(text, "sliver.obj", "sliver");
  // Edge (1,2) of the cube now meets the sliver and the side face: still closed as indices go?
  CHECK_THROWS_WITH(validate_assembly(a), "sliver.obj:13: component 'sliver': triangle 3 is degenerate: zero area, "
                                          "its vertices are collinear");
  ValidateOptions repair;
  repair.repair = true;
  const ValidateResult r = validate_assembly(a, repair);
  REQUIRE(r.components[0].repairs.size() == 1);
  CHECK_THAT(r.components[0].repairs[0], Catch::StartsWith("removed 1 zero-area triangle"));
  CHECK(a.components[0].mesh.volume() == Approx(1.0));
}

TEST_CASE("validate_assembly: two nested shells (a cavity) are valid, repair orients both", "[io]") {
  // Outer cube [0,3]^3 outward, inner cube [1,2]^3 inward (a hollow box).
  auto cube = [](double lo, double hi, bool outward) {
    std::string s;
    for (int i = 0; i < 8; ++i)
      s += "v " + std::to_string(i & 1 ? hi : lo) + " " + std::to_string(i & 2 ? hi : lo) + " " +
           std::to_string(i & 4 ? hi : lo) + "\n";
    return s;
  };
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {1, 3, 7, 5}, {3, 2, 6, 7}, {2, 0, 4, 6}};
  auto faces = [&](int base, bool outward) {
    std::string s;
    for (const auto& q : quads) {
      s += "f";
      for (int k = 0; k < 4; ++k) s += " " + std::to_string(base + 1 + q[outward ? k : 3 - k]);
      s += "\n";
    }
    return s;
  };
  Assembly good;
  good.components = read_obj(cube(0, 3, true) + cube(1, 2, false) + faces(0, true) + faces(8, false), "box.obj", "box");
  CHECK(good.components[0].mesh.volume() == Approx(26.0));
  CHECK_NOTHROW(validate_assembly(good));
  // Both shells reversed: repair must reverse both, not only flip the sign of the total.
  Assembly bad;
  bad.components = read_obj(cube(0, 3, true) + cube(1, 2, false) + faces(0, false) + faces(8, true), "box.obj", "box");
  CHECK_THROWS_WITH(validate_assembly(bad), Catch::Contains("inside-out"));
  ValidateOptions repair;
  repair.repair = true;
  const ValidateResult r = validate_assembly(bad, repair);
  CHECK(r.components[0].repairs == std::vector<std::string>{"reversed 24 triangles of inside-out shells"});
  CHECK(bad.components[0].mesh.volume() == Approx(26.0));
}
