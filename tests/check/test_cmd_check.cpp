// `symhex check` end to end: each writer's output, broken meshes, --against an assembly.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "hex_mesh_builders.h"
#include "support/test_support.h"
#include "symhex/io/write_hex_mesh.h"

using namespace symhex;
namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

/// An OBJ with one `o` group per axis-aligned box (outward triangles).
void write_boxes_obj(const fs::path& path, const std::vector<std::pair<std::string, std::pair<Vec3, Vec3>>>& boxes) {
  std::ofstream out(path);
  int base = 0;
  for (const auto& [name, box] : boxes) {
    const Vec3 lo = box.first, hi = box.second;
    out << "o " << name << "\n";
    for (int k = 0; k < 8; ++k)
      out << "v " << ((k & 1) ? hi.x : lo.x) << ' ' << ((k & 2) ? hi.y : lo.y) << ' ' << ((k & 4) ? hi.z : lo.z) << "\n";
    // Corner k = x-bit | y-bit << 1 | z-bit << 2; quads counter-clockwise seen from outside.
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
      out << "f " << base + q[0] + 1 << ' ' << base + q[1] + 1 << ' ' << base + q[2] + 1 << "\n";
      out << "f " << base + q[0] + 1 << ' ' << base + q[2] + 1 << ' ' << base + q[3] + 1 << "\n";
    }
    base += 8;
  }
}

Json report_of(const fs::path& dir) { return Json::parse(symhex::test::read_text(dir / "report.json")); }

HexMesh two_blocks(bool conformal) {
  HexMesh a = symhex::test::make_block_mesh(2, 2, 2, {0, 0, 0}, {1, 1, 1});
  a.component_ids.assign(a.hexes.size(), 0);
  HexMesh b = conformal ? symhex::test::make_block_mesh(2, 2, 2, {0, 0, 1}, {1, 1, 2})
                        : symhex::test::make_block_mesh(3, 3, 3, {0, 0, 1}, {1, 1, 2});
  b.component_ids.assign(b.hexes.size(), 1);
  symhex::test::append_mesh(a, b);
  merge_coincident_nodes(a, 1e-9);  // the shared corners (conformal: the whole shared face)
  a.component_names = {"lower", "upper"};
  return a;
}

}  // namespace

TEST_CASE("symhex check: a clean block from .vtu and .msh, and .inp read back through meshio", "[check][cli]") {
  const fs::path dir = symhex::test::fresh_dir("cmd_check_writers");
  const HexMesh m = symhex::test::make_ring_mesh(2, 24, 3, 1, 2, 1);
  write_hex_mesh((dir / "ring.vtu").string(), m);
  write_hex_mesh((dir / "ring.msh").string(), m);
  write_hex_mesh((dir / "ring.inp").string(), m);
  auto conv = symhex::test::run_python((symhex::test::source_dir() / "tests/check/convert_meshio.py").string(),
                                       {(dir / "ring.inp").string(), (dir / "ring_from_inp.vtu").string(), "vtu-zlib"});
  REQUIRE(conv.exit_code == 0);
  for (const char* file : {"ring.vtu", "ring.msh", "ring_from_inp.vtu"}) {
    const fs::path out = dir / (std::string("out_") + file);
    auto r = symhex::test::run_symhex({"check", (dir / file).string(), "--out", out.string()});
    INFO(file << "\n" << r.out << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.out.find("verdict: ok") != std::string::npos);
    const Json j = report_of(out);
    CHECK(j["check"]["hexahedra"] == m.hexes.size());
    CHECK(j["check"]["nodes"] == m.nodes.size());
    CHECK(j["check"]["pieces"] == 1);
    CHECK(j["check"]["inverted"] == 0);
    CHECK(j["check"]["duplicate_nodes"] == 0);
    CHECK(j["check"]["open_boundary_edges"] == 0);
    CHECK(j["check"]["overused_faces"] == 0);
    CHECK(j["check"]["min_scaled_jacobian"].get<double>() > 0.9);
    CHECK(j["check"]["share_scaled_jacobian_ge_0_5"].get<double>() == 1.0);
    const double kPi = std::acos(-1.0);
    CHECK(j["check"]["volume"].get<double>() == Approx(24 * 0.5 * std::sin(2 * kPi / 24) * 3));
    CHECK(j["verdict"] == "ok");
    for (const char* key : {"hexahedra", "nodes", "volume", "boundary_area", "duplicate_nodes", "overused_faces",
                            "open_boundary_edges", "pieces", "inverted", "min_scaled_jacobian", "mean_scaled_jacobian",
                            "share_scaled_jacobian_ge_0_5"})
      CHECK(j["check"].contains(key));
  }
}

TEST_CASE("symhex check: a split node is flagged, exit 0", "[check][cli]") {
  const fs::path dir = symhex::test::fresh_dir("cmd_check_split");
  HexMesh m = symhex::test::make_block_mesh(3, 3, 3, {0, 0, 0}, {1, 1, 1});
  // Hex 0's corner 6: the crack it opens reaches the outer boundary along edges.
  m.nodes.push_back(m.nodes[m.hexes[0][6]]);
  m.hexes[0][6] = static_cast<std::uint32_t>(m.nodes.size() - 1);
  write_vtu((dir / "split.vtu").string(), m);
  auto r = symhex::test::run_symhex({"check", (dir / "split.vtu").string(), "--out", (dir / "out").string()});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("verdict: problems: 1 duplicate nodes") != std::string::npos);
  const Json j = report_of(dir / "out");
  CHECK(j["check"]["duplicate_nodes"] == 1);
  CHECK(j["check"]["open_boundary_edges"].get<int>() > 0);
  CHECK(j["verdict"] == "problems");
}

TEST_CASE("symhex check --against: a non-conformal interface is caught, a conformal one is not", "[check][cli]") {
  const fs::path dir = symhex::test::fresh_dir("cmd_check_against");
  write_boxes_obj(dir / "boxes.obj", {{"lower", {{0, 0, 0}, {1, 1, 1}}}, {"upper", {{0, 0, 1}, {1, 1, 2}}}});
  {
    write_msh((dir / "nonconformal.msh").string(), two_blocks(false));
    const fs::path out = dir / "out_nc";
    auto r = symhex::test::run_symhex({"check", (dir / "nonconformal.msh").string(), "--against", (dir / "boxes.obj").string(),
                                       "--out", out.string()});
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    const Json j = report_of(out);
    CHECK(j["check"]["pieces"] == 2);
    CHECK(j["check"]["duplicate_nodes"] == 0);
    CHECK(j["check"]["open_boundary_edges"] == 0);  // two closed shells pass every edge test...
    CHECK(j["against"]["interface_quads"] == 4 + 9);  // ...but their quads lie on the interface
    CHECK(j["against"]["component_mapping"] == "name");
    CHECK(j["against"]["max_boundary_distance"].get<double>() < 1e-12);
    CHECK(j["against"]["volume_deviation_rel"].get<double>() == Approx(0.0).margin(1e-12));
    CHECK(j["verdict"] == "problems");
    CHECK(r.out.find("13 interface quads") != std::string::npos);
  }
  {
    write_vtu((dir / "conformal.vtu").string(), two_blocks(true));
    const fs::path out = dir / "out_c";
    auto r = symhex::test::run_symhex({"check", (dir / "conformal.vtu").string(), "--out", out.string(), "--against",
                                       (dir / "boxes.obj").string()});
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    const Json j = report_of(out);
    CHECK(j["check"]["pieces"] == 1);
    CHECK(j["against"]["interface_quads"] == 0);
    CHECK(j["against"]["components"][0]["mesh_volume"].get<double>() == Approx(1.0));
    CHECK(j["against"]["components"][1]["mesh_volume"].get<double>() == Approx(1.0));
    CHECK(j["verdict"] == "ok");
  }
  {
    // Without component ids the rule is "on the surfaces of two different components".
    HexMesh m = two_blocks(false);
    m.component_ids.clear();
    m.component_names.clear();
    write_vtu((dir / "anonymous.vtu").string(), m);
    const fs::path out = dir / "out_anon";
    auto r = symhex::test::run_symhex({"check", (dir / "anonymous.vtu").string(), "--against", (dir / "boxes.obj").string(),
                                       "--out", out.string()});
    REQUIRE(r.exit_code == 0);
    const Json j = report_of(out);
    CHECK(j["against"]["component_mapping"] == "none");
    CHECK(j["against"]["interface_quads"] == 13);
  }
  {
    // A mesh shifted off the input: the boundary distance says so.
    HexMesh m = two_blocks(true);
    for (auto& p : m.nodes) p.x += 0.01;
    write_vtu((dir / "shifted.vtu").string(), m);
    const fs::path out = dir / "out_shift";
    auto r = symhex::test::run_symhex({"check", (dir / "shifted.vtu").string(), "--against", (dir / "boxes.obj").string(),
                                       "--out", out.string()});
    REQUIRE(r.exit_code == 0);
    const Json j = report_of(out);
    CHECK(j["against"]["max_boundary_distance"].get<double>() == Approx(0.01));
    CHECK(j["against"]["max_boundary_distance_rel"].get<double>() == Approx(0.01 / std::sqrt(6.0)));
  }
}

TEST_CASE("symhex check: unreadable files exit 1 and write nothing, bad usage exits 2", "[check][cli]") {
  const fs::path dir = symhex::test::fresh_dir("cmd_check_errors");
  std::ofstream(dir / "broken.vtu") << "<VTKFile type=\"PolyData\">\n";
  auto r = symhex::test::run_symhex({"check", (dir / "broken.vtu").string(), "--out", (dir / "out").string()});
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("broken.vtu: VTK XML type 'PolyData' is not an UnstructuredGrid") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "out" / "report.json"));
  r = symhex::test::run_symhex({"check", (dir / "missing.msh").string(), "--out", (dir / "out").string()});
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("missing.msh: no such file") != std::string::npos);
  r = symhex::test::run_symhex({"check"});
  CHECK(r.exit_code == 2);
  HexMesh m = symhex::test::make_block_mesh(1, 1, 1, {0, 0, 0}, {1, 1, 1});
  write_vtu((dir / "cube.vtu").string(), m);
  r = symhex::test::run_symhex({"check", (dir / "cube.vtu").string(), "--against", "--out", (dir / "out").string()});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--against needs at least one INPUT") != std::string::npos);
  r = symhex::test::run_symhex({"check", (dir / "cube.vtu").string(), (dir / "cube.vtu").string()});
  CHECK(r.exit_code == 2);
  r = symhex::test::run_symhex({"check", (dir / "cube.vtu").string(), "--against", (dir / "nope.obj").string(), "--out",
                                (dir / "out").string()});
  CHECK(r.exit_code == 1);
  CHECK_FALSE(fs::exists(dir / "out" / "report.json"));
}

TEST_CASE("symhex check on the checked-in broken meshes: each flagged", "[check][cli]") {
  const fs::path data = symhex::test::source_dir() / "tests/data/meshes";
  const fs::path dir = symhex::test::fresh_dir("cmd_check_corpus");
  auto check = [&](const std::string& file, const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args = {"check", (data / file).string(), "--out", (dir / file).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    auto r = symhex::test::run_symhex(args);
    INFO(file << "\n" << r.out << r.err);
    REQUIRE(r.exit_code == 0);
    return report_of(dir / file);
  };
  Json j = check("split_node.vtu");
  CHECK(j["check"]["duplicate_nodes"] == 1);
  CHECK(j["check"]["open_boundary_edges"] == 6);
  CHECK(j["verdict"] == "problems");
  j = check("missing_hex.msh");
  CHECK(j["check"]["boundary_area"].get<double>() == Approx(60.0));
  CHECK(j["check"]["volume"].get<double>() == Approx(26.0));
  CHECK(j["check"]["open_boundary_edges"] == 0);
  j = check("overused_face.vtu");
  CHECK(j["check"]["overused_faces"] == 1);
  CHECK(j["verdict"] == "problems");
  j = check("inverted_hex.vtu");
  CHECK(j["check"]["inverted"] == 1);
  CHECK(j["check"]["min_scaled_jacobian"].get<double>() == Approx(-1.0));
  CHECK(j["check"]["examples"]["inverted_hexahedra"][0] == 3);
  j = check("two_blocks_nonconformal.msh", {"--against", (data / "two_boxes.obj").string()});
  CHECK(j["check"]["pieces"] == 2);
  CHECK(j["against"]["interface_quads"] == 13);
  CHECK(j["verdict"] == "problems");
  j = check("two_blocks_conformal.vtu", {"--against", (data / "two_boxes.obj").string()});
  CHECK(j["check"]["pieces"] == 1);
  CHECK(j["against"]["interface_quads"] == 0);
  CHECK(j["verdict"] == "ok");
  for (const char* bad : {"tet.vtu", "tet.msh", "version2.msh", "bad_node.msh"}) {
    auto r = symhex::test::run_symhex({"check", (data / bad).string(), "--out", (dir / bad).string()});
    CHECK(r.exit_code == 1);
    CHECK(r.err.find(bad) != std::string::npos);
    CHECK_FALSE(fs::exists(dir / bad / "report.json"));
  }
}
