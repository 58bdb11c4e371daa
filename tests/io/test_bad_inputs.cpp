// The bad-input corpus (tests/data/bad): each file through `symhex info --out DIR` gives
// exit code 1, one line on stderr with the exact message, and leaves DIR without any file.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "support/test_support.h"

using namespace symhex::test;
namespace fs = std::filesystem;

namespace {

std::string bad(const std::string& name) { return (source_dir() / "tests/data/bad" / name).string(); }

// Runs info on `file` and checks exit code 1, the message (after "symhex info: <path>"),
// one line only, and that the output folder holds nothing.
void expect_rejected(const std::string& name, const std::string& message_after_path, int code = 1) {
  const fs::path out = fresh_dir("bad_" + name);
  const std::string path = bad(name);
  const RunResult r = run_symhex({"info", path, "--out", out.string()});
  INFO(r.err);
  CHECK(r.exit_code == code);
  CHECK(r.err == "symhex info: " + path + message_after_path + "\n");
  CHECK(r.out.empty());
  CHECK((!fs::exists(out) || list_dir(out).empty()));
}

}  // namespace

TEST_CASE("bad input: empty file", "[io][bad]") { expect_rejected("empty.stl", ": empty file"); }

TEST_CASE("bad input: unknown extension", "[io][bad]") {
  expect_rejected("mesh.xyz", ": unknown extension '.xyz' (expected .obj, .off or .stl)");
}

TEST_CASE("bad input: garbage text with a mesh extension", "[io][bad]") {
  expect_rejected("garbage.obj", ":1: not an OBJ statement: 'hello,'");
  expect_rejected("garbage.off", ":1: not an OFF file: expected 'OFF', found 'This'");
  expect_rejected("garbage.stl", ": not an STL file: no 'solid' keyword and too short (27 bytes) for a binary STL");
}

TEST_CASE("bad input: truncated ASCII STL", "[io][bad]") {
  expect_rejected("truncated.stl", ":12: truncated: file ends inside solid 'cube' (expected 'endloop')");
}

TEST_CASE("bad input: binary STL whose triangle count disagrees with its size", "[io][bad]") {
  expect_rejected("bad_count.stl", ": binary STL header announces 12 triangles (684 bytes) but the file has 184 bytes");
}

TEST_CASE("bad input: OBJ face with an out-of-range index", "[io][bad]") {
  expect_rejected("index_out_of_range.obj", ":10: component 'tet': face 3 references vertex 9, only 4 defined");
}

TEST_CASE("bad input: OBJ face with index 0", "[io][bad]") {
  expect_rejected("index_zero.obj", ":8: component 'tet': face 1 references vertex 0 (OBJ indices start at 1)");
}

TEST_CASE("bad input: NaN and inf coordinates", "[io][bad]") {
  expect_rejected("nan.obj", ":4: vertex 3 has a non-finite coordinate");
  expect_rejected("inf.stl", ":13: component 'spike': triangle 1 has a non-finite coordinate");
}

TEST_CASE("bad input: open mesh", "[io][bad]") {
  expect_rejected("open.off", ":8: component 'open': mesh is open: 3 boundary edges, first (0, 1) at triangle 0");
}

TEST_CASE("bad input: non-manifold edge", "[io][bad]") {
  expect_rejected("nonmanifold.obj",
                  ":9: component 'bowtie': edge (0, 1) is shared by 4 triangles (non-manifold) at triangle 0");
}

TEST_CASE("bad input: inconsistently oriented faces", "[io][bad]") {
  expect_rejected("inconsistent.off", ":8: component 'inconsistent': inconsistent orientation: triangles 0 and 2 "
                                      "run edge (1, 2) in the same direction (3 such edges)");
}

TEST_CASE("bad input: inside-out part", "[io][bad]") {
  expect_rejected("inside_out.off", ": component 'inside_out': inside-out: enclosed volume is -0.166667 (normals "
                                    "point inward; --repair reverses them)");
}

TEST_CASE("bad input: zero-volume part", "[io][bad]") {
  expect_rejected("zero_volume.obj", ": component 'flat': encloses zero volume (volume 0, area 2)");
}

TEST_CASE("bad input: self-intersecting part", "[io][bad]") {
  expect_rejected("self_intersecting.obj", ":13: component 'pair': self-intersects: triangles 2 and 4 intersect");
}

TEST_CASE("bad input: OBJ group without faces", "[io][bad]") {
  expect_rejected("empty_group.obj", ":10: group 'nothing_here' has no faces");
}

TEST_CASE("bad input: degenerate triangle (repeated vertex)", "[io][bad]") {
  expect_rejected("repeated_vertex.off", ":11: component 'repeated_vertex': triangle 4 is degenerate: vertex 0 repeated");
}

TEST_CASE("bad input: near-duplicate vertex leaves the mesh open", "[io][bad]") {
  expect_rejected("near_duplicate.obj", ":9: component 'tet': mesh is open: 4 boundary edges, first (1, 3) at triangle 1");
}

TEST_CASE("bad input: nonexistent file", "[io][bad]") {
  expect_rejected("does_not_exist.stl", ": cannot open: No such file or directory");
}

TEST_CASE("bad usage exits 2 and writes nothing", "[io][bad]") {
  const fs::path out = fresh_dir("bad_usage");
  RunResult r = run_symhex({"info", "--out", out.string()});
  CHECK(r.exit_code == 2);
  CHECK(r.err == "symhex info: info: missing input (see 'symhex help')\n");
  r = run_symhex({"info", bad("open.off"), "--bogus", "--out", out.string()});
  CHECK(r.exit_code == 2);
  CHECK(r.err == "symhex info: info: unknown option --bogus\n");
  CHECK((!fs::exists(out) || list_dir(out).empty()));
}

TEST_CASE("a bad file among good ones fails the whole run and writes nothing", "[io][bad]") {
  const fs::path out = fresh_dir("bad_mixed");
  const RunResult r = run_symhex({"info", bad("inside_out.off"), bad("open.off"), "--repair", "--out", out.string()});
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("open.off:8: component 'open': mesh is open"));
  CHECK((!fs::exists(out) || list_dir(out).empty()));
}

TEST_CASE("bad input: the repairable corpus files pass with --repair", "[io][bad]") {
  for (const char* name : {"inconsistent.off", "inside_out.off", "near_duplicate.obj"}) {
    const fs::path out = fresh_dir(std::string("repair_") + name);
    const RunResult r = run_symhex({"info", bad(name), "--repair", "--out", out.string()});
    INFO(name << ": " << r.err);
    CHECK(r.exit_code == 0);
    CHECK(fs::exists(out / "report.json"));
    CHECK_THAT(r.out, Catch::Contains("repaired: component '"));
  }
}
