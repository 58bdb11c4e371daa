// Reading and validating large meshes: CSV rows `stage,triangles,seconds,cpu_seconds` on stdout
// (wall clock, and process CPU time: the two differ on a loaded machine or with TBB threads).
// A torus revolved from a k-gon profile with s segments (2·k·s triangles) is written as
// binary STL, ASCII STL and OBJ into a temporary folder, then read and validated.
//   usage: bench_io [TRIANGLES...]   (default 100000 1000000)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <unistd.h>
#include <string>
#include <vector>

#include "models/models.h"
#include "symhex/io/read_assembly.h"
#include "symhex/io/validate_assembly.h"

using namespace symhex;
namespace fs = std::filesystem;

namespace {

struct Clock {
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  std::clock_t cpu = std::clock();
};
// "seconds,cpu_seconds" since t0.
std::string seconds_since(const Clock& t0) {
  const double w = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0.wall).count();
  const double c = static_cast<double>(std::clock() - t0.cpu) / CLOCKS_PER_SEC;
  char b[64];
  std::snprintf(b, sizeof b, "%.4f,%.4f", w, c);
  return b;
}

void write_binary_stl(const std::string& path, const TriangleMesh& m) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  char header[80] = "solid bench (binary)";
  std::fwrite(header, 1, 80, f);
  const std::uint32_t n = static_cast<std::uint32_t>(m.triangles.size());
  std::fwrite(&n, 4, 1, f);
  for (const auto& t : m.triangles) {
    float rec[12] = {0, 0, 0};
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) rec[3 + 3 * k + c] = static_cast<float>(m.vertices[t[k]][c]);
    std::fwrite(rec, sizeof rec, 1, f);
    const std::uint16_t attr = 0;
    std::fwrite(&attr, 2, 1, f);
  }
  std::fclose(f);
}

void write_ascii_stl(const std::string& path, const TriangleMesh& m) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::fprintf(f, "solid bench\n");
  for (const auto& t : m.triangles) {
    std::fprintf(f, "facet normal 0 0 0\nouter loop\n");
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = m.vertices[t[k]];
      std::fprintf(f, "vertex %.9g %.9g %.9g\n", p.x, p.y, p.z);
    }
    std::fprintf(f, "endloop\nendfacet\n");
  }
  std::fprintf(f, "endsolid bench\n");
  std::fclose(f);
}

void write_obj(const std::string& path, const TriangleMesh& m) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::fprintf(f, "o bench\n");
  for (const Vec3& p : m.vertices) std::fprintf(f, "v %.17g %.17g %.17g\n", p.x, p.y, p.z);
  for (const auto& t : m.triangles) std::fprintf(f, "f %u %u %u\n", t[0] + 1, t[1] + 1, t[2] + 1);
  std::fclose(f);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<long> sizes;
  for (int i = 1; i < argc; ++i) sizes.push_back(std::atol(argv[i]));
  if (sizes.empty()) sizes = {100000, 1000000};
  const fs::path dir = fs::temp_directory_path() / ("symhex_bench_io_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::printf("stage,triangles,seconds,cpu_seconds\n");
  for (long target : sizes) {
    // 2·k·s ≈ target with s = 2k.
    const int k = std::max(3, static_cast<int>(std::lround(std::sqrt(target / 4.0))));
    const int s = 2 * k;
    std::vector<Vec2> profile;
    for (int i = 0; i < k; ++i) {
      const double a = 2 * M_PI * i / k;
      profile.push_back({3.0 + std::cos(a), std::sin(a)});
    }
    const TriangleMesh torus = models::revolve_profile(profile, s);
    const std::size_t n = torus.triangles.size();
    const std::string bin = (dir / "torus_bin.stl").string(), asc = (dir / "torus_ascii.stl").string(),
                      obj = (dir / "torus.obj").string();
    write_binary_stl(bin, torus);
    write_ascii_stl(asc, torus);
    write_obj(obj, torus);
    for (const auto& [stage, path] : {std::pair<std::string, std::string>{"read_stl_binary", bin},
                                      {"read_stl_ascii", asc}, {"read_obj", obj}}) {
      Clock t0;
      Assembly a = read_assembly({path});
      std::printf("%s,%zu,%s\n", stage.c_str(), a.triangle_count(), seconds_since(t0).c_str());
      std::fflush(stdout);
      if (stage == "read_stl_binary") {
        ValidateOptions fast;
        fast.check_self_intersection = false;
        t0 = Clock();
        validate_assembly(a, fast);
        std::printf("validate_topology,%zu,%s\n", n, seconds_since(t0).c_str());
        std::fflush(stdout);
        t0 = Clock();
        validate_assembly(a);
        std::printf("validate_with_self_intersection,%zu,%s\n", n, seconds_since(t0).c_str());
        std::fflush(stdout);
        ValidateOptions repair;
        repair.repair = true;
        repair.check_self_intersection = false;
        t0 = Clock();
        validate_assembly(a, repair);
        std::printf("repair_and_validate_topology,%zu,%s\n", n, seconds_since(t0).c_str());
        std::fflush(stdout);
      }
    }
  }
  fs::remove_all(dir);
  return 0;
}
