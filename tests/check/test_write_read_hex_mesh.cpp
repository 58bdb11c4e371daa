// Writers read back by independent readers (meshio, Gmsh), our readers on files written by
// meshio and Gmsh, and the readers' error messages.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "hex_mesh_builders.h"
#include "support/test_support.h"
#include "symhex/check/check_hex_mesh.h"
#include "symhex/check/scaled_jacobian.h"
#include "symhex/core/error.h"
#include "symhex/io/read_hex_mesh.h"
#include "symhex/io/write_hex_mesh.h"

using namespace symhex;
namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

std::string script(const std::string& name) { return (symhex::test::source_dir() / "tests/check" / name).string(); }

/// A revolved ring (component "ring") plus a unit cube and a twisted hex (component "twisted part"),
/// with cell and kind ids: non-planar faces, several components, non-trivial coordinates.
HexMesh writer_fixture() {
  HexMesh m = symhex::test::make_ring_mesh(2, 12, 2, 1.0, 1.7, 0.9);
  m.component_ids.assign(m.hexes.size(), 0);
  HexMesh extra;
  std::array<Vec3, 8> cube = {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
  const auto twisted = symhex::test::make_twisted_hex(0.7);
  for (int k = 0; k < 8; ++k) extra.nodes.push_back(cube[k] + Vec3{3, 0, 0});
  for (int k = 0; k < 8; ++k) extra.nodes.push_back(twisted[k] + Vec3{5, 0.1, 0.3});
  extra.hexes.push_back({0, 1, 2, 3, 4, 5, 6, 7});
  extra.hexes.push_back({8, 9, 10, 11, 12, 13, 14, 15});
  extra.component_ids = {1, 1};
  symhex::test::append_mesh(m, extra);
  m.component_names = {"ring", "twisted part"};
  for (std::size_t h = 0; h < m.hexes.size(); ++h) {
    m.cell_ids.push_back(static_cast<std::int32_t>(h % 5));
    m.kind_ids.push_back(static_cast<std::int32_t>(h % 3));
  }
  return m;
}

struct CanonicalHex {
  std::vector<double> corners;
  int component, cell, kind;
  bool operator<(const CanonicalHex& o) const {
    return std::tie(corners, component, cell, kind) < std::tie(o.corners, o.component, o.cell, o.kind);
  }
  bool operator==(const CanonicalHex& o) const {
    return corners == o.corners && component == o.component && cell == o.cell && kind == o.kind;
  }
};

std::vector<CanonicalHex> canonical(const HexMesh& m, bool with_cell_kind) {
  std::vector<CanonicalHex> out;
  for (std::size_t h = 0; h < m.hexes.size(); ++h) {
    CanonicalHex c;
    for (auto v : m.hexes[h]) c.corners.insert(c.corners.end(), {m.nodes[v].x, m.nodes[v].y, m.nodes[v].z});
    c.component = m.component_ids.empty() ? -1 : m.component_ids[h];
    c.cell = with_cell_kind && !m.cell_ids.empty() ? m.cell_ids[h] : -1;
    c.kind = with_cell_kind && !m.kind_ids.empty() ? m.kind_ids[h] : -1;
    out.push_back(c);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<CanonicalHex> canonical(const Json& j, bool with_cell_kind) {
  std::vector<CanonicalHex> out;
  for (const auto& h : j["hexahedra"]) {
    CanonicalHex c;
    for (const auto& p : h["corners"])
      for (const auto& x : p) c.corners.push_back(x.get<double>());
    c.component = h["component"].get<int>();
    c.cell = with_cell_kind ? h["cell"].get<int>() : -1;
    c.kind = with_cell_kind ? h["kind"].get<int>() : -1;
    out.push_back(c);
  }
  std::sort(out.begin(), out.end());
  return out;
}

Json run_meshio(const fs::path& file, const std::vector<std::string>& names = {}) {
  std::vector<std::string> args = {file.string()};
  args.insert(args.end(), names.begin(), names.end());
  auto r = symhex::test::run_python(script("read_back_meshio.py"), args);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  return Json::parse(r.out);
}

/// Every hex read back by meshio has a positive Jacobian at all corners (VTK order) and the
/// volume meshio's coordinates give matches ours.
void check_positive_and_volumes(const Json& j, const HexMesh& m) {
  double py_volume = 0;
  for (const auto& h : j["hexahedra"]) {
    CHECK(h["min_corner_det"].get<double>() > 0);
    py_volume += h["volume"].get<double>();
  }
  CHECK(py_volume == Approx(check_hex_mesh(m).volume).epsilon(1e-12));
}

}  // namespace

TEST_CASE("write_vtu: meshio reads counts, coordinates, connectivity and ids back", "[check][io]") {
  const HexMesh m = writer_fixture();
  const fs::path dir = symhex::test::fresh_dir("vtu");
  write_vtu((dir / "m.vtu").string(), m);
  const Json j = run_meshio(dir / "m.vtu");
  CHECK(j["points"].get<std::size_t>() == m.nodes.size());
  CHECK(j["hexahedra"].size() == m.hexes.size());
  CHECK(canonical(j, true) == canonical(m, true));
  check_positive_and_volumes(j, m);
}

TEST_CASE("write_msh: meshio and Gmsh read it back, physical groups per component", "[check][io]") {
  const HexMesh m = writer_fixture();
  const fs::path dir = symhex::test::fresh_dir("msh");
  const fs::path file = dir / "m.msh";
  write_msh(file.string(), m);
  const Json j = run_meshio(file);
  CHECK(j["points"].get<std::size_t>() == m.nodes.size());
  CHECK(canonical(j, true) == canonical(m, true));
  check_positive_and_volumes(j, m);

  auto g = symhex::test::run_python(script("read_back_gmsh.py"), {file.string()});
  INFO(g.err);
  REQUIRE(g.exit_code == 0);
  const Json gj = Json::parse(g.out);
  CHECK(gj["nodes"].get<std::size_t>() == m.nodes.size());
  REQUIRE(gj["volumes"].size() == 2);
  CHECK(gj["volumes"][0]["names"][0] == "ring");
  CHECK(gj["volumes"][0]["hexahedra"].get<std::size_t>() == m.hexes.size() - 2);
  CHECK(gj["volumes"][1]["names"][0] == "twisted part");
  CHECK(gj["volumes"][1]["hexahedra"].get<std::size_t>() == 2);
  for (const auto& v : gj["volumes"]) CHECK(v["min_det"].get<double>() > 0);

  auto c = symhex::test::run_command("gmsh -check " + file.string() + " 2>&1");
  INFO(c.out);
  CHECK(c.exit_code == 0);
  CHECK(c.out.find("Error") == std::string::npos);
  CHECK(c.out.find("Warning") == std::string::npos);
  CHECK(c.out.find("2 entities") != std::string::npos);
  CHECK(c.out.find("Done checking mesh coherence") != std::string::npos);
}

TEST_CASE("write_inp: meshio reads C3D8 elements and one ELSET per component", "[check][io]") {
  const HexMesh m = writer_fixture();
  const fs::path dir = symhex::test::fresh_dir("inp");
  write_inp((dir / "m.inp").string(), m);
  const std::string text = symhex::test::read_text(dir / "m.inp");
  CHECK(text.find("*ELEMENT, TYPE=C3D8") != std::string::npos);
  CHECK(text.find("*ELSET, ELSET=ring\n") != std::string::npos);
  CHECK(text.find("*ELSET, ELSET=twisted_part\n") != std::string::npos);
  const Json j = run_meshio(dir / "m.inp", {"ring", "twisted_part"});
  CHECK(j["points"].get<std::size_t>() == m.nodes.size());
  CHECK(canonical(j, false) == canonical(m, false));
  check_positive_and_volumes(j, m);
}

TEST_CASE("write_hex_mesh: a unit cube from every writer has volume 1 and positive Jacobians", "[check][io]") {
  HexMesh m;
  m.nodes = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  m.hexes = {{0, 1, 2, 3, 4, 5, 6, 7}};
  const fs::path dir = symhex::test::fresh_dir("cube");
  for (const char* ext : {".vtu", ".msh", ".inp"}) {
    const fs::path file = dir / (std::string("cube") + ext);
    write_hex_mesh(file.string(), m);
    const Json j = run_meshio(file);
    REQUIRE(j["hexahedra"].size() == 1);
    CHECK(j["hexahedra"][0]["volume"].get<double>() == Approx(1.0));
    CHECK(j["hexahedra"][0]["min_corner_det"].get<double>() == Approx(1.0));
  }
  CHECK_THROWS_AS(write_hex_mesh((dir / "cube.stl").string(), m), UsageError);
}

TEST_CASE("read_hex_mesh: our .vtu and .msh round-trip exactly", "[check][io]") {
  const HexMesh m = writer_fixture();
  const fs::path dir = symhex::test::fresh_dir("roundtrip");
  for (const char* ext : {".vtu", ".msh"}) {
    const fs::path file = dir / (std::string("m") + ext);
    write_hex_mesh(file.string(), m);
    ReadHexMeshInfo info;
    const HexMesh r = read_hex_mesh(file.string(), &info);
    INFO(ext);
    CHECK(r.nodes == m.nodes);
    CHECK(r.hexes == m.hexes);
    CHECK(r.component_ids == m.component_ids);
    CHECK(r.cell_ids == m.cell_ids);
    CHECK(r.kind_ids == m.kind_ids);
    CHECK(r.component_names == m.component_names);
    CHECK(info.format == (std::string(ext) == ".vtu" ? "vtu-appended" : "msh-4.1-ascii"));
  }
}

TEST_CASE("read_hex_mesh: files written by meshio (ascii, base64, zlib VTU, ascii and binary MSH)", "[check][io]") {
  const HexMesh m = writer_fixture();
  const fs::path dir = symhex::test::fresh_dir("meshio_written");
  write_vtu((dir / "ours.vtu").string(), m);
  write_msh((dir / "ours.msh").string(), m);
  for (const char* variant : {"vtu-ascii", "vtu-base64", "vtu-zlib"}) {
    const fs::path out = dir / (std::string(variant) + ".vtu");
    auto r = symhex::test::run_python(script("convert_meshio.py"), {(dir / "ours.vtu").string(), out.string(), variant});
    INFO(variant << ": " << r.err);
    REQUIRE(r.exit_code == 0);
    ReadHexMeshInfo info;
    const HexMesh back = read_hex_mesh(out.string(), &info);
    REQUIRE(back.nodes.size() == m.nodes.size());
    if (std::string(variant) == "vtu-ascii") {  // meshio writes ASCII with 11 significant digits
      for (std::size_t k = 0; k < m.nodes.size(); ++k) CHECK(distance(back.nodes[k], m.nodes[k]) < 1e-9);
    } else {
      CHECK(back.nodes == m.nodes);
    }
    CHECK(back.hexes == m.hexes);
    CHECK(back.component_ids == m.component_ids);
    CHECK(back.cell_ids == m.cell_ids);
    CHECK(back.kind_ids == m.kind_ids);
    CHECK(info.format == (std::string(variant) == "vtu-ascii" ? "vtu-ascii" : "vtu-binary"));
  }
  {
    const fs::path out = dir / "meshio-ascii.msh";
    auto r = symhex::test::run_python(script("convert_meshio.py"), {(dir / "ours.msh").string(), out.string(), "msh-ascii"});
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const HexMesh back = read_hex_mesh(out.string());
    CHECK(canonical(back, false) == canonical(m, false));
    CHECK(check_hex_mesh(back).volume == Approx(check_hex_mesh(m).volume));
  }
  {
    const fs::path out = dir / "meshio-binary.msh";
    auto r = symhex::test::run_python(script("convert_meshio.py"), {(dir / "ours.msh").string(), out.string(), "msh-binary"});
    REQUIRE(r.exit_code == 0);
    ReadHexMeshInfo info;
    const HexMesh back = read_hex_mesh(out.string(), &info);
    CHECK(info.format == "msh-4.1-binary");
    CHECK(canonical(back, false) == canonical(m, false));
    CHECK(back.component_ids.size() == m.hexes.size());
    CHECK(back.cell_ids == m.cell_ids);
  }
}

TEST_CASE("read_hex_mesh: appended raw / base64 VTU, compressed or not (as VTK and ParaView write)", "[check][io]") {
  const HexMesh m = writer_fixture();
  const fs::path dir = symhex::test::fresh_dir("vtk_appended");
  write_vtu((dir / "ours.vtu").string(), m);
  for (const char* variant : {"vtu-base64", "vtu-zlib"})
    for (const char* encoding : {"raw", "base64"}) {
      const fs::path inline_file = dir / (std::string(variant) + ".vtu");
      const fs::path out = dir / (std::string(variant) + "-appended-" + encoding + ".vtu");
      auto r = symhex::test::run_python(script("convert_meshio.py"), {(dir / "ours.vtu").string(), inline_file.string(), variant});
      REQUIRE(r.exit_code == 0);
      r = symhex::test::run_python(script("vtu_to_appended.py"), {inline_file.string(), out.string(), encoding});
      INFO(variant << " " << encoding << ": " << r.err);
      REQUIRE(r.exit_code == 0);
      ReadHexMeshInfo info;
      const HexMesh back = read_hex_mesh(out.string(), &info);
      CHECK(info.format == "vtu-appended");
      CHECK(back.nodes == m.nodes);
      CHECK(back.hexes == m.hexes);
      CHECK(back.component_ids == m.component_ids);
      CHECK(back.kind_ids == m.kind_ids);
      // meshio reads the raw ones too (an independent check of the converted file).
      if (std::string(encoding) == "raw") CHECK(run_meshio(out)["hexahedra"].size() == m.hexes.size());
    }
}

TEST_CASE("read_hex_mesh: a mesh made by Gmsh (ASCII and binary), boundary quads skipped", "[check][io]") {
  const fs::path dir = symhex::test::fresh_dir("gmsh_box");
  const bool binary = GENERATE(false, true);
  const fs::path file = dir / (binary ? "box_binary.msh" : "box.msh");
  std::vector<std::string> args = {file.string()};
  if (binary) args.push_back("binary");
  auto r = symhex::test::run_python(script("make_gmsh_box.py"), args);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  ReadHexMeshInfo info;
  const HexMesh m = read_hex_mesh(file.string(), &info);
  CHECK(info.format == (binary ? "msh-4.1-binary" : "msh-4.1-ascii"));
  CHECK(m.hexes.size() == 8);
  CHECK(info.skipped_lower_dimensional > 0);
  REQUIRE(m.component_names.size() == 1);
  CHECK(m.component_names[0] == "box");
  const CheckResult c = check_hex_mesh(m);
  CHECK(c.volume == Approx(2.0));
  CHECK(c.inverted == 0);
  CHECK(c.pieces == 1);
  CHECK(c.open_boundary_edges == 0);
  CHECK(c.boundary_area == Approx(10.0));
}

TEST_CASE("read_hex_mesh: clear errors naming the file and the element", "[check][io]") {
  const fs::path data = symhex::test::source_dir() / "tests/data/meshes";
  const fs::path dir = symhex::test::fresh_dir("read_errors");
  CHECK_THROWS_WITH(read_hex_mesh((dir / "nothing.vtu").string()), Catch::EndsWith("nothing.vtu: no such file"));
  CHECK_THROWS_WITH(read_hex_mesh((data / "tet.vtu").string()),
                    Catch::EndsWith("tet.vtu: cell 0 is a tetra (VTK type 10); only hexahedra (VTK type 12) are supported"));
  CHECK_THROWS_WITH(read_hex_mesh((data / "tet.msh").string()),
                    Catch::EndsWith("tet.msh:23: element 1 is a tetrahedron (Gmsh type 4); only hexahedra (type 5) are supported"));
  CHECK_THROWS_WITH(read_hex_mesh((data / "version2.msh").string()), Catch::Contains("MSH version 2.2 not supported"));
  CHECK_THROWS_WITH(read_hex_mesh((data / "bad_node.msh").string()),
                    Catch::EndsWith("bad_node.msh: element 1 references undefined node 9"));
  std::ofstream(dir / "empty.msh").close();
  CHECK_THROWS_WITH(read_hex_mesh((dir / "empty.msh").string()), Catch::EndsWith("empty.msh: empty file"));
  std::ofstream(dir / "garbage.vtu") << "hello, not xml\n";
  CHECK_THROWS_WITH(read_hex_mesh((dir / "garbage.vtu").string()), Catch::Contains("not a VTK XML file"));
  std::ofstream(dir / "m.stl") << "solid x\n";
  CHECK_THROWS_WITH(read_hex_mesh((dir / "m.stl").string()), Catch::Contains("unknown hex mesh format '.stl'"));
  CHECK_THROWS_AS(read_hex_mesh((dir / "m.stl").string()), InputError);
  // A truncated binary VTU.
  HexMesh cube = symhex::test::make_block_mesh(2, 2, 2, {0, 0, 0}, {1, 1, 1});
  write_vtu((dir / "cut.vtu").string(), cube);
  std::string bytes = symhex::test::read_text(dir / "cut.vtu");
  std::ofstream(dir / "cut.vtu", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  CHECK_THROWS_WITH(read_hex_mesh((dir / "cut.vtu").string()), Catch::Contains("cut.vtu: DataArray"));
}
