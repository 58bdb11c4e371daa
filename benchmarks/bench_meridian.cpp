// Meridian stage speed: the footprint construction per component (outline arrangement, and
// with --join the reference Polygon_set_2 join of every triangle image), then the whole
// stage (build_meridian_arrangement). Classification is run first and not timed here.
// CSV on stdout: model,component,footprint_triangles,step,seconds,cpu_seconds,footprints,area,peak_rss_mb
// (seconds: wall clock; cpu_seconds: this thread's CPU time, the figure to compare on a
// machine shared with other jobs; step: outline, join or stage).
// Usage: bench_meridian [--join] [INPUT...]
//   without INPUT: the bundled examples next to this program (<build>/examples) and
//   ../shared/data/occt_ball_socket/Ball_assembly.obj (the fine real mesh: > 14 min with --join).
#include <sys/resource.h>
#include <time.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "meridian/compute_footprints.h"
#include "symhex/classify/classify_assembly.h"
#include "symhex/io/read_assembly.h"
#include "symhex/meridian/make_meridian_inputs.h"

using namespace symhex;
namespace fs = std::filesystem;

namespace {

double peak_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

double thread_cpu() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Timer {
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  double cpu = thread_cpu();
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count(); }
  double cpu_seconds() const { return thread_cpu() - cpu; }
};

double total_area(const std::vector<Footprint>& fps) {
  double a = 0;
  for (const auto& f : fps) a += f.area;
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  bool join = false;
  std::vector<std::string> inputs;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--join") join = true;
    else inputs.push_back(a);
  }
  if (inputs.empty()) {
    const fs::path bin = fs::weakly_canonical(fs::absolute(fs::path(argv[0]))).parent_path();
    for (const char* m : {"flange", "hub_casing", "discs_c10_c4", "engine5", "stack"})
      inputs.push_back((bin.parent_path() / "examples" / (std::string(m) + ".obj")).string());
    inputs.push_back((bin.parent_path().parent_path().parent_path() / "shared" / "data" / "occt_ball_socket" /
                      "Ball_assembly.obj").lexically_normal().string());
  }
  std::printf("model,component,footprint_triangles,step,seconds,cpu_seconds,footprints,area,peak_rss_mb\n");
  for (const std::string& path : inputs) {
    const std::string model = fs::path(path).stem().string();
    const Assembly assembly = read_assembly({path});
    const ClassifyResult cls = classify_assembly(assembly, std::nullopt);
    const auto in = make_meridian_inputs(cls);
    const Tolerance tol(assembly.bbox(), MeridianOptions{}.tolerance);
    const CylindricalFrame frame(cls.axis);
    for (std::size_t c = 0; c < assembly.components.size(); ++c) {
      const TriangleMesh& mesh = assembly.components[c].mesh;
      const auto tris = detail::collect_footprint_triangles(mesh, frame, in[c], tol);
      if (tris.images.empty()) continue;
      const char* name = assembly.components[c].name.c_str();
      for (int method = 0; method < (join ? 2 : 1); ++method) {
        const Timer t;
        const auto fps = method == 0 ? detail::compute_footprints(mesh, static_cast<std::int32_t>(c), frame, in[c], tol)
                                     : detail::compute_footprints_by_join(mesh, static_cast<std::int32_t>(c), frame, in[c], tol);
        std::printf("%s,%s,%zu,%s,%.3f,%.3f,%zu,%.9g,%.0f\n", model.c_str(), name, tris.images.size(),
                    method == 0 ? "outline" : "join", t.seconds(), t.cpu_seconds(), fps.size(), total_area(fps), peak_mb());
        std::fflush(stdout);
      }
    }
    const Timer t;
    const MeridianArrangement m = build_meridian_arrangement(assembly, cls.axis, in);
    std::printf("%s,all,,stage,%.3f,%.3f,%zu,%.9g,%.0f\n", model.c_str(), t.seconds(), t.cpu_seconds(),
                m.footprints.size(), total_area(m.footprints), peak_mb());
    std::fflush(stdout);
  }
  return 0;
}
