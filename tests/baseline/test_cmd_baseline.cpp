// `symhex baseline` end to end: report.json, baseline.vtu read back with meshio, errors.
#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/test_support.h"

using namespace symhex::test;
using Json = nlohmann::json;

namespace {

Json read_json(const std::filesystem::path& p) { return Json::parse(read_text(p)); }

std::string read_vtu_script() { return (source_dir() / "tests" / "baseline" / "read_vtu.py").string(); }

// Writes one OBJ group "crossed": two overlapping boxes as one (self-intersecting) surface.
std::filesystem::path write_crossed_boxes(const std::filesystem::path& dir) {
  const auto path = dir / "crossed.obj";
  std::ofstream f(path);
  f << "o crossed\n";
  for (double s : {0.0, 1.0})
    for (int i = 0; i < 8; ++i)
      f << "v " << (i & 1 ? 2 + s : s) << ' ' << (i & 2 ? 2 + s : s) << ' ' << (i & 4 ? 2 + s : s) << '\n';
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (int box = 0; box < 2; ++box)
    for (const auto& q : quads)
      f << "f " << 8 * box + q[0] + 1 << ' ' << 8 * box + q[1] + 1 << ' ' << 8 * box + q[2] + 1 << ' '
        << 8 * box + q[3] + 1 << '\n';
  return path;
}

void check_report_against_vtu(const std::filesystem::path& out, std::size_t components) {
  const Json report = read_json(out / "report.json");
  const Json& b = report.at("baseline");
  REQUIRE(b.at("components").size() == components);
  std::size_t tets = 0, nodes = 0;
  for (const Json& c : b.at("components")) {
    tets += c.at("tetrahedra").get<std::size_t>();
    nodes += c.at("nodes").get<std::size_t>();
    const double v = c.at("volume").get<double>(), vin = c.at("input_volume").get<double>();
    CHECK(std::abs(v - vin) <= 1e-6 * vin);
    CHECK(c.at("seconds").get<double>() >= 0);
  }
  CHECK(b.at("tetrahedra").get<std::size_t>() == tets);
  CHECK(b.at("nodes").get<std::size_t>() == nodes);
  CHECK(b.at("mean_edge_length").get<double>() > 0);
  CHECK(report.at("timings").contains("baseline"));

  const RunResult py = run_python(read_vtu_script(), {(out / "baseline.vtu").string()});
  INFO(py.err);
  REQUIRE(py.exit_code == 0);
  const Json vtu = Json::parse(py.out);
  CHECK(vtu.at("points").get<std::size_t>() == nodes);
  CHECK(vtu.at("cells").at("tetra").get<std::size_t>() == tets);
  CHECK(vtu.at("cells").size() == 1);
  std::vector<int> ids;
  for (std::size_t i = 0; i < components; ++i) ids.push_back(static_cast<int>(i));
  CHECK(vtu.at("cell_data").at("component_id").get<std::vector<int>>() == ids);
  CHECK(vtu.at("min_volume").get<double>() > 0);
  CHECK(vtu.at("volume").get<double>() == Approx(b.at("volume").get<double>()).epsilon(1e-9));
}

}  // namespace

TEST_CASE("symhex baseline on the bundled stack, boundary kept (Y): three components", "[baseline][cli]") {
  const auto input = bundled_example("stack.obj");
  const auto out = fresh_dir("baseline_stack_y");
  const RunResult r = run_symhex({"baseline", input.string(), "--keep-boundary", "--quiet", "--out", out.string()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const Json b = read_json(out / "report.json").at("baseline");
  CHECK(b.at("tetgen_switches").get<std::string>().back() == 'Y');
  CHECK(b.at("components")[0].at("name") == "shaft");
  CHECK(b.at("components")[1].at("name") == "sleeve");
  CHECK(b.at("components")[2].at("name") == "disc");
  // No --size: H = assembly diagonal / 40 (box 120 x 120 x 100).
  CHECK(b.at("size").get<double>() == Approx(std::sqrt(120.0 * 120 * 2 + 100.0 * 100) / 40).epsilon(1e-3));
  check_report_against_vtu(out, 3);
}

TEST_CASE("symhex baseline on the bundled stack at the default size", "[baseline][cli][slow]") {
  const auto out = fresh_dir("baseline_stack");
  const RunResult r = run_symhex({"baseline", bundled_example("stack.obj").string(), "--quiet", "--out", out.string()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  check_report_against_vtu(out, 3);
}

TEST_CASE("symhex baseline --size: smaller H, more tets, bad values exit 2", "[baseline][cli]") {
  const auto dir = fresh_dir("baseline_size");
  // The crossed-box file's first box alone, as a small quick model.
  const auto box = dir / "box.obj";
  {
    std::ofstream f(box);
    f << "o box\nv 0 0 0\nv 4 0 0\nv 0 3 0\nv 4 3 0\nv 0 0 2\nv 4 0 2\nv 0 3 2\nv 4 3 2\n"
         "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
  }
  const RunResult coarse = run_symhex({"baseline", box.string(), "--size", "1", "--out", (dir / "c").string()});
  const RunResult fine = run_symhex({"baseline", box.string(), "--size=0.5", "--out", (dir / "f").string()});
  REQUIRE(coarse.exit_code == 0);
  REQUIRE(fine.exit_code == 0);
  const Json bc = read_json(dir / "c" / "report.json").at("baseline");
  const Json bf = read_json(dir / "f" / "report.json").at("baseline");
  CHECK(bc.at("size").get<double>() == 1.0);
  CHECK(bf.at("size").get<double>() == 0.5);
  const double ratio = bf.at("tetrahedra").get<double>() / bc.at("tetrahedra").get<double>();
  CHECK(ratio > 8.0 / 3.0);
  CHECK(ratio < 8.0 * 3.0);
  CHECK(bf.at("volume").get<double>() == Approx(24.0).epsilon(1e-9));
  check_report_against_vtu(dir / "f", 1);

  for (const char* bad : {"0", "-1", "abc", "nan", "inf", "1e-400x"}) {
    const auto out = dir / (std::string("bad_") + bad);
    const RunResult r = run_symhex({"baseline", box.string(), "--size", bad, "--out", out.string()});
    INFO("--size " << bad << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("--size") != std::string::npos);
    CHECK(!std::filesystem::exists(out / "report.json"));
  }
  CHECK(run_symhex({"baseline", box.string(), "--size"}).exit_code == 2);
  CHECK(run_symhex({"baseline"}).exit_code == 2);
}

TEST_CASE("symhex baseline on a self-intersecting component: exit 1, one clear line", "[baseline][cli]") {
  const auto dir = fresh_dir("baseline_crossed");
  const auto input = write_crossed_boxes(dir);
  // The validation's off switch lets the input reach TetGen, which must reject it cleanly.
  const RunResult r = run_symhex({"baseline", input.string(), "--no-self-intersection-check", "--size", "0.5",
                                  "--out", (dir / "out").string()});
  INFO(r.err);
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("component 'crossed'") != std::string::npos);
  CHECK(r.err.find("self-intersection") != std::string::npos);
  CHECK(r.err.find("TetGen code 3") != std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK(r.out.empty());  // TetGen's chatter does not reach stdout
  CHECK(!std::filesystem::exists(dir / "out" / "report.json"));
  // With the validation on, it is refused before TetGen (exit 1 too).
  const RunResult v = run_symhex({"baseline", input.string(), "--size", "0.5", "--out", (dir / "out2").string()});
  CHECK(v.exit_code == 1);
}

TEST_CASE("symhex baseline on engine5, which TetGen rejects: exit 1, one line naming the component",
          "[baseline][cli][slow]") {
  // TetGen 1.5.0 gives up on engine5 at the default size: with one version of the model an
  // `Assertion 0` abort in refineregion (the forked child turns it into "TetGen crashed"),
  // with the current one code 4 (very small input feature) on 'casing'.
  const auto dir = fresh_dir("baseline_engine5");
  const RunResult r = run_symhex({"baseline", bundled_example("engine5.obj").string(), "--quiet", "--out",
                                  (dir / "out").string()});
  INFO(r.err);
  if (r.exit_code == 0) {
    WARN("TetGen no longer rejects engine5: this test has lost its case");
  } else {
    CHECK(r.exit_code == 1);
    const bool crashed = r.err.find("TetGen crashed on component '") != std::string::npos;
    const bool failed = r.err.find("TetGen failed on component '") != std::string::npos;
    CHECK((crashed || failed));
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(r.out.empty());
    CHECK(!std::filesystem::exists(dir / "out" / "report.json"));
  }
}
