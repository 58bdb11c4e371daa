// `symhex mesh --intent coarse`: transition bands placed by the decomposition, meshed
// conformally with the revolve cells on both sides (docs/transitions.md "Bands in the
// decomposition"). Columns may still be left out on this branch (another stage makes them
// mesh): the assertions are on the band cells, their two faces and the counts.
#include <catch2/catch.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "support/test_support.h"
#include "symhex/check/scaled_jacobian.h"
#include "symhex/core/hex_mesh.h"
#include "symhex/io/read_hex_mesh.h"

using namespace symhex;
using namespace symhex::test;
using Json = nlohmann::json;

namespace {

struct Meshed {
  Json report, decomposition;
  HexMesh mesh;
};

Meshed mesh_model(const std::string& model, const std::string& intent, std::vector<std::string> extra = {}) {
  const auto out = fresh_dir("coarse_" + model + "_" + intent);
  std::vector<std::string> args{"mesh", bundled_example(model + ".obj").string(), "--intent", intent, "--quiet",
                                "--format", "vtu", "--out", out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = run_symhex(args);
  INFO(model << " --intent " << intent << ": " << r.err);
  REQUIRE(r.exit_code == 0);
  Meshed m;
  m.report = Json::parse(read_text(out / "report.json"));
  std::string vtu;
  for (const auto& f : list_dir(out))
    if (f.size() > 4 && f.substr(f.size() - 4) == ".vtu") vtu = (out / f).string();
  REQUIRE(!vtu.empty());
  m.mesh = read_hex_mesh(vtu);
  return m;
}

using Face = std::array<std::uint32_t, 4>;
Face face_key(const Hex& h, int f) {
  static const int kFaces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  Face k{h[kFaces[f][0]], h[kFaces[f][1]], h[kFaces[f][2]], h[kFaces[f][3]]};
  std::sort(k.begin(), k.end());
  return k;
}

struct BandFaces {
  std::size_t hexes = 0;
  double min_sj = 1;
  std::size_t with_revolve = 0;  // band faces shared with a revolve hex (the coarse side, or a fine-side revolve)
  std::size_t with_sector = 0;   // band faces shared with a column hex (the fine side)
  std::size_t overused = 0;      // faces in more than two hexes
};

BandFaces measure_band_faces(const HexMesh& m) {
  std::map<Face, std::vector<std::size_t>> faces;
  for (std::size_t h = 0; h < m.hexes.size(); ++h)
    for (int f = 0; f < 6; ++f) faces[face_key(m.hexes[h], f)].push_back(h);
  BandFaces b;
  for (std::size_t h = 0; h < m.hexes.size(); ++h) {
    if (m.kind_ids[h] != static_cast<std::int32_t>(CellKind::kTransition)) continue;
    ++b.hexes;
    std::array<Vec3, 8> c;
    for (int k = 0; k < 8; ++k) c[k] = m.nodes[m.hexes[h][k]];
    b.min_sj = std::min(b.min_sj, scaled_jacobian(c));
    for (int f = 0; f < 6; ++f) {
      const auto& users = faces[face_key(m.hexes[h], f)];
      if (users.size() > 2) ++b.overused;
      for (auto o : users) {
        if (o == h) continue;
        if (m.kind_ids[o] == static_cast<std::int32_t>(CellKind::kRevolve)) ++b.with_revolve;
        if (m.kind_ids[o] == static_cast<std::int32_t>(CellKind::kSector)) ++b.with_sector;
      }
    }
  }
  return b;
}

}  // namespace

TEST_CASE("symhex mesh --intent coarse: hub_casing's bands are conformal with the revolve cells beyond", "[sweep][cli][coarse]") {
  const Meshed coarse = mesh_model("hub_casing", "coarse");
  const Meshed fine = mesh_model("hub_casing", "fine");
  const Json& rc = coarse.report;
  INFO(rc["warnings"].dump());
  // The bands are there and meshed.
  std::size_t bands = 0;
  for (const auto& c : rc["cells"])
    if (c["kind"] == "transition") {
      ++bands;
      CHECK(c["meshed"].get<bool>());
    }
  REQUIRE(bands >= 1);
  CHECK(rc["volume_fractions"]["transition"].get<double>() > 0);
  // Two group counts: the fine one and a coarser one.
  const auto divs = rc["mesh"]["group_divisions"].get<std::vector<int>>();
  REQUIRE(divs.size() >= 2);
  CHECK(*std::min_element(divs.begin(), divs.end()) < *std::max_element(divs.begin(), divs.end()));
  // Band cells: good hexes, every face used at most twice, the coarse faces shared with revolve hexes.
  const BandFaces b = measure_band_faces(coarse.mesh);
  CHECK(b.hexes > 0);
  CHECK(b.min_sj >= 0.3);
  CHECK(b.overused == 0);
  CHECK(b.with_revolve > 0);
  // The band's fine side (the nodes it shares with the pad column's sector hexes, on the
  // column's widened linking line) carries exactly the fine group's angle list, which is what
  // the column's arcs carry (DESIGN.md conformity rule 3).
  int m_fine = 0;
  double phase = 0;
  for (const auto& g : rc["mesh"]["angular_groups"])
    if (!g["orders"].empty()) {
      m_fine = g["divisions"].get<int>();
      phase = g["phase"].get<double>();
    }
  REQUIRE(m_fine > 0);
  std::vector<char> in_sector(coarse.mesh.nodes.size(), 0);
  for (std::size_t h = 0; h < coarse.mesh.hexes.size(); ++h)
    if (coarse.mesh.kind_ids[h] == static_cast<std::int32_t>(CellKind::kSector))
      for (auto v : coarse.mesh.hexes[h]) in_sector[v] = 1;
  std::size_t on_fine = 0, off_list = 0;
  for (std::size_t h = 0; h < coarse.mesh.hexes.size(); ++h) {
    if (coarse.mesh.kind_ids[h] != static_cast<std::int32_t>(CellKind::kTransition)) continue;
    for (auto v : coarse.mesh.hexes[h]) {
      if (!in_sector[v]) continue;
      const Vec3& p = coarse.mesh.nodes[v];
      ++on_fine;
      const double j = (std::atan2(p.y, p.x) - phase) * m_fine / (2 * M_PI);
      if (std::abs(j - std::round(j)) > 1e-6) ++off_list;
    }
  }
  CHECK(on_fine > 0);
  CHECK(off_list == 0);
  // Whole mesh: nothing hanging, nothing inverted.
  const Json& ck = rc["check"];
  CHECK(ck["inverted"].get<int>() == 0);
  CHECK(ck["duplicate_nodes"].get<int>() == 0);
  CHECK(ck["overused_faces"].get<int>() == 0);
  CHECK(ck["open_boundary_edges"].get<int>() == 0);
  CHECK(ck["misoriented_faces"].get<int>() == 0);
  // Fewer elements than fine, a larger direct share.
  CHECK(rc["mesh"]["hexahedra"].get<long>() < fine.report["mesh"]["hexahedra"].get<long>());
  CHECK(rc["mesh"]["direct_share"].get<double>() > fine.report["mesh"]["direct_share"].get<double>());
}
