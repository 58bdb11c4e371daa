// Classification speed: seconds per step and peak memory at 1e4, 1e5, 1e6 triangles.
// CSV on stdout: triangles,step,seconds,peak_rss_mb. Goal: <= 3 s per million triangles
// on one core (the stage is single-threaded).
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "classify/classify_detail.h"
#include "symhex/classify/classify_assembly.h"
#include "symhex/classify/detect_axis.h"

using namespace symhex;

namespace {

double peak_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

// A flange-like star prism of ~n triangles: a C12 lobed rim, the wall refined in z.
TriangleMesh make_mesh(std::size_t target) {
  const int layers = std::max(1, static_cast<int>(std::sqrt(target / 40.0)));
  const int k = std::max(24, static_cast<int>(target / (2.0 * layers + 2)));
  TriangleMesh m;
  const double R = 40, a = 1.5, h = 10;
  for (int l = 0; l <= layers; ++l)
    for (int i = 0; i < k; ++i) {
      const double t = 2 * M_PI * i / k, r = R + a * std::cos(12 * t);
      m.vertices.push_back({r * std::cos(t), r * std::sin(t), h * l / layers});
    }
  const std::uint32_t c0 = static_cast<std::uint32_t>(m.vertices.size());
  m.vertices.push_back({0, 0, 0});
  m.vertices.push_back({0, 0, h});
  for (int l = 0; l < layers; ++l)
    for (int i = 0; i < k; ++i) {
      const std::uint32_t a0 = l * k + i, a1 = l * k + (i + 1) % k, b0 = (l + 1) * k + i, b1 = (l + 1) * k + (i + 1) % k;
      m.triangles.push_back({a0, a1, b1});
      m.triangles.push_back({a0, b1, b0});
    }
  for (int i = 0; i < k; ++i) {
    m.triangles.push_back({c0, static_cast<std::uint32_t>((i + 1) % k), static_cast<std::uint32_t>(i)});
    m.triangles.push_back({c0 + 1, static_cast<std::uint32_t>(layers * k + i), static_cast<std::uint32_t>(layers * k + (i + 1) % k)});
  }
  return m;
}

template <class F>
double seconds(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::size_t> sizes = {10000, 100000, 1000000};
  if (argc > 1) sizes = {static_cast<std::size_t>(std::atof(argv[1]))};
  std::printf("triangles,step,seconds,peak_rss_mb\n");
  for (std::size_t n : sizes) {
    Assembly as;
    as.components.push_back({"bench", "", 0, make_mesh(n)});
    const std::size_t nt = as.components[0].mesh.triangles.size();
    const Axis axis{{0, 0, 0}, {0, 0, 1}};
    const ClassifyOptions o;
    const Tolerance tol = make_tolerance(as.bbox(), o.tolerance);
    const CylindricalFrame frame(axis);
    detail::ComponentGeometry g;
    std::unique_ptr<detail::SurfaceDistance> surface;
    detail::FaceSplit split;
    ComponentSymmetry cs;
    const double t_geom = seconds([&] { g = detail::make_component_geometry(as.components[0].mesh, frame, tol, o); });
    const double t_tree = seconds([&] { surface = std::make_unique<detail::SurfaceDistance>(as.components[0].mesh); });
    const double t_split = seconds([&] { split = detail::split_faces(g, *surface, frame, tol, o); });
    const double t_faces = seconds([&] { cs.faces = detail::describe_faces(g, split, tol, o); });
    const double t_cyclic = seconds([&] {
      std::vector<std::uint32_t> promote;
      detail::detect_cyclic_groups(g, split, promote, *surface, frame, o, cs);
    });
    ClassifyResult full;
    const double t_total = seconds([&] { full = classify_assembly(as, axis, o); });
    const double t_axis = seconds([&] { (void)detect_axis(as, o); });
    const double mb = peak_mb();
    std::printf("%zu,geometry,%.3f,%.0f\n%zu,aabb_tree,%.3f,%.0f\n%zu,triangles_and_faces,%.3f,%.0f\n", nt, t_geom, mb, nt,
                t_tree, mb, nt, t_split, mb);
    std::printf("%zu,face_loops,%.3f,%.0f\n%zu,cyclic_groups,%.3f,%.0f\n", nt, t_faces, mb, nt, t_cyclic, mb);
    std::printf("%zu,classify_assembly_given_axis,%.3f,%.0f\n%zu,detect_axis,%.3f,%.0f\n", nt, t_total, mb, nt, t_axis, mb);
    std::printf("%zu,order_found,%d,%.0f\n", nt, full.components[0].order, mb);
    std::fflush(stdout);
  }
  return 0;
}
