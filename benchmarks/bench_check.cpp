// bench_check [N] [DIR]: the mesh check, writers and readers on an N×N×N structured block
// (default N = 100: 1e6 hexes) with a gentle twist so the Jacobians vary. CSV rows on stdout:
// what,hexahedra,nodes,seconds,cpu_seconds,extra. Files go to DIR (kept) or a temporary folder (removed).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "symhex/check/check_hex_mesh.h"
#include "symhex/io/read_hex_mesh.h"
#include "symhex/io/write_hex_mesh.h"

using namespace symhex;

namespace {
HexMesh make_twisted_block(int n) {
  HexMesh m;
  m.nodes.reserve(static_cast<std::size_t>(n + 1) * (n + 1) * (n + 1));
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const double x = double(i) / n - 0.5, y = double(j) / n - 0.5, z = double(k) / n, a = 0.5 * z;
        m.nodes.push_back({x * std::cos(a) - y * std::sin(a), x * std::sin(a) + y * std::cos(a), z});
      }
  auto id = [&](int i, int j, int k) { return static_cast<std::uint32_t>(i + (n + 1) * (j + (n + 1) * k)); };
  m.hexes.reserve(static_cast<std::size_t>(n) * n * n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        m.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1),
                           id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)});
  m.component_ids.assign(m.hexes.size(), 0);
  m.component_names = {"block"};
  return m;
}

double last_cpu = 0;  // CPU seconds of the last measured call (the machine may be shared)
template <class F>
double seconds(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  f();
  last_cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 100;
  const std::filesystem::path dir = argc > 2 ? argv[2] : std::filesystem::temp_directory_path() / "symhex_bench_check";
  std::filesystem::create_directories(dir);
  HexMesh m;
  const double t_build = seconds([&] { m = make_twisted_block(n); });
  std::printf("what,hexahedra,nodes,seconds,cpu_seconds,extra\n");
  auto row = [&](const char* what, double s, const std::string& extra) {
    std::printf("%s,%zu,%zu,%.4f,%.4f,%s\n", what, m.hexes.size(), m.nodes.size(), s, last_cpu, extra.c_str());
    std::fflush(stdout);
  };
  row("build_block", t_build, "");
  CheckResult r;
  const double t_check = seconds([&] { r = check_hex_mesh(m); });
  row("check_hex_mesh", t_check,
      "min_sj=" + std::to_string(r.min_scaled_jacobian) + ";pieces=" + std::to_string(r.pieces) +
          ";open=" + std::to_string(r.open_boundary_edges));
  for (const char* ext : {".vtu", ".msh", ".inp"}) {
    const std::string file = (dir / (std::string("block") + ext)).string();
    const double t = seconds([&] { write_hex_mesh(file, m); });
    row((std::string("write") + ext).c_str(), t, "bytes=" + std::to_string(std::filesystem::file_size(file)));
  }
  for (const char* ext : {".vtu", ".msh"}) {
    const std::string file = (dir / (std::string("block") + ext)).string();
    HexMesh back;
    const double t = seconds([&] { back = read_hex_mesh(file); });
    row((std::string("read") + ext).c_str(), t, back.hexes == m.hexes ? "identical" : "DIFFERENT");
  }
  if (argc <= 2) std::filesystem::remove_all(dir);  // an explicit DIR keeps the files
  return 0;
}
