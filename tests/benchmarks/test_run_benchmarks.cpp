// benchmarks/run_benchmarks.py: the quick suite's machine-readable rows (columns, sane
// values, ratio columns), and a model symhex cannot mesh keeping its rows with the reason.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "support/test_support.h"

using namespace symhex;
using Json = nlohmann::json;

namespace {

std::string script() { return (test::source_dir() / "benchmarks" / "run_benchmarks.py").string(); }

Json run_suite(const std::vector<std::string>& extra, const std::string& tag) {
  const auto out = test::fresh_dir(tag);
  std::vector<std::string> args{"--build", test::binary_dir().string(), "--out", out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  const test::RunResult r = test::run_python(script(), args);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  // The CSV on stdout and in results.csv, the JSON in results.json, the tables in results.md.
  REQUIRE(r.out.rfind("model,tool,intent,size,elements,nodes,", 0) == 0);
  REQUIRE(std::filesystem::exists(out / "results.csv"));
  REQUIRE(std::filesystem::exists(out / "results.md"));
  REQUIRE(std::filesystem::exists(out / "results.json"));
  return Json::parse(test::read_text(out / "results.json"));
}

const Json* find_row(const Json& rows, const std::string& tool, const std::string& intent) {
  for (const Json& r : rows)
    if (r.value("tool", "") == tool && r.value("intent", "") == intent) return &r;
  return nullptr;
}

bool starts_with_ok(const Json& row) { return row.value("status", "").rfind("ok", 0) == 0; }

}  // namespace

TEST_CASE("run_benchmarks --quick: hub_casing rows of every tool with ratios", "[benchmarks][slow]") {
  const Json res = run_suite({"--quick"}, "bench_quick");
  const std::vector<std::string> columns = res.at("columns").get<std::vector<std::string>>();
  for (const char* c : {"elements", "nodes", "direct_share", "mean_edge_length", "seconds", "peak_memory_mb",
                        "min_scaled_jacobian", "mean_scaled_jacobian", "stage_seconds", "status", "tet_elements_at_mel",
                        "hex_per_tet_elements", "hex_per_tet_nodes", "mesh_per_tetgen_seconds",
                        "mesh_per_tetgen_seconds_at_mel", "hex_per_gmsh_tet_elements_at_mel"})
    CHECK(std::find(columns.begin(), columns.end(), c) != columns.end());
  const Json& rows = res.at("rows");
  // symhex fine + coarse, tetgen, tetgen@hex fine + coarse, gmsh-tet, gmsh-tet@hex fine + coarse, gmsh-hex
  CHECK(rows.size() == 9);
  for (const char* intent : {"fine", "coarse"}) {
    INFO(intent);
    const Json* hex = find_row(rows, "symhex", intent);
    REQUIRE(hex != nullptr);
    REQUIRE(hex->value("status", "") == "ok");
    CHECK(hex->at("model") == "hub_casing");
    CHECK(hex->at("elements").get<long>() > 0);
    CHECK(hex->at("nodes").get<long>() > hex->at("elements").get<long>() / 8);
    const double size = hex->at("size").get<double>(), mel = hex->at("mean_edge_length").get<double>();
    CHECK(mel > 0.2 * size);
    CHECK(mel < 2.0 * size);
    CHECK(hex->at("min_scaled_jacobian").get<double>() > 0);
    CHECK(hex->at("mean_scaled_jacobian").get<double>() <= 1.0);
    CHECK(hex->at("direct_share").get<double>() >= 0);
    CHECK(hex->at("direct_share").get<double>() <= 1);
    CHECK(hex->at("seconds").get<double>() > 0);
    CHECK(hex->at("peak_memory_mb").get<double>() > 1);
    CHECK(hex->at("stages").contains("classify"));
    CHECK(hex->at("stages").contains("mesh"));
    const Json* tet = find_row(rows, "tetgen@hex", intent);
    REQUIRE(tet != nullptr);
    REQUIRE(starts_with_ok(*tet));
    CHECK(tet->at("size").get<double>() == Approx(mel));
    CHECK(tet->at("elements").get<long>() > 0);
    // The ratio columns on the symhex row are the counts' quotients.
    CHECK(hex->at("tet_elements_at_mel") == tet->at("elements"));
    CHECK(hex->at("hex_per_tet_elements").get<double>() ==
          Approx(double(hex->at("elements").get<long>()) / tet->at("elements").get<long>()));
    CHECK(hex->at("hex_per_tet_nodes").get<double>() ==
          Approx(double(hex->at("nodes").get<long>()) / tet->at("nodes").get<long>()));
    CHECK(hex->at("hex_per_tet_elements_mel3").get<double>() > 0);
    const Json* gmsh_mel = find_row(rows, "gmsh-tet@hex", intent);
    REQUIRE(gmsh_mel != nullptr);
    REQUIRE(starts_with_ok(*gmsh_mel));
    CHECK(gmsh_mel->at("elements").get<long>() > 0);
    CHECK(hex->at("gmsh_tet_elements_at_mel") == gmsh_mel->at("elements"));
    CHECK(hex->at("hex_per_gmsh_tet_nodes_at_mel").get<double>() ==
          Approx(double(hex->at("nodes").get<long>()) / gmsh_mel->at("nodes").get<long>()));
    // Gmsh re-meshes: its mean edge comes near the hex mesh's (TetGen's need not).
    CHECK(gmsh_mel->at("mean_edge_length").get<double>() == Approx(mel).epsilon(0.3));
    const Json* at_h = find_row(rows, "tetgen", "");
    REQUIRE(at_h != nullptr);
    REQUIRE(at_h->value("status", "") == "ok");
    CHECK(hex->at("mesh_per_tetgen_seconds").get<double>() ==
          Approx(hex->at("seconds").get<double>() / at_h->at("seconds").get<double>()));
  }
  for (const char* tool : {"gmsh-tet", "gmsh-hex"}) {
    INFO(tool);
    const Json* g = find_row(rows, tool, "");
    REQUIRE(g != nullptr);
    REQUIRE(starts_with_ok(*g));
    CHECK(g->at("elements").get<long>() > 0);
  }
  // Gmsh's subdivision splits every tet into 4 hexes.
  CHECK(find_row(rows, "gmsh-hex", "")->at("elements").get<long>() ==
        4 * find_row(rows, "gmsh-tet", "")->at("elements").get<long>());
}

TEST_CASE("run_benchmarks: a model that fails keeps its rows with the reason", "[benchmarks]") {
  const auto bad = test::source_dir() / "tests" / "data" / "bad" / "open.off";
  const Json res = run_suite({"--model", bad.string(), "--tools", "symhex,tetgen,tetgen@hex", "--timeout", "60"},
                             "bench_bad");
  const Json& rows = res.at("rows");
  REQUIRE(rows.size() == 5);  // symhex fine + coarse, tetgen, tetgen@hex fine + coarse
  for (const Json& r : rows) {
    INFO(r.dump());
    CHECK(r.at("model") == "open");
    CHECK(r.value("status", "") != "ok");
    CHECK(!r.value("status", "").empty());
    CHECK(!r.contains("elements"));
  }
  const Json* hex = find_row(rows, "symhex", "fine");
  REQUIRE(hex != nullptr);
  CHECK(hex->at("status").get<std::string>().rfind("exit 1", 0) == 0);
  CHECK(find_row(rows, "tetgen@hex", "fine")->at("status").get<std::string>().find("no hex mean edge length") !=
        std::string::npos);
}
