// Revolve throughput without I/O: hexes per second of revolve_quad_mesh on one core, and
// the memory of the result against the budget 32 B per hex + 24 B per node (+ 12 B of ids
// per hex). Prints CSV rows on stdout:
//   bench,hexahedra,nodes,seconds,hexahedra_per_second,cpu_seconds,hexahedra_per_cpu_second,
//   mesh_bytes,budget_bytes,peak_rss_mb
// seconds: wall clock; cpu_seconds: the process's user + system time (page faults included),
// which does not depend on other load; fresh = the first run (new memory), warm = the best
// of three into kept capacity. mesh_bytes is what the result's vectors hold allocated
// (capacity x element size), budget_bytes = hexes x (32 + 12) + nodes x 24.
#include <sys/resource.h>
#include <time.h>

#include <chrono>
#include <cstdio>

#include "symhex/sweep/revolve_quad_mesh.h"

using namespace symhex;

static QuadMesh structured_profile(int nr, int nz) {
  QuadMesh q;
  for (int k = 0; k <= nz; ++k)
    for (int i = 0; i <= nr; ++i) q.nodes.push_back({10.0 + 40.0 * i / nr, 100.0 * k / nz});
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nr; ++i) {
      const std::uint32_t a = k * (nr + 1) + i;
      q.quads.push_back({a, a + 1, a + 1 + (nr + 1), a + (nr + 1)});
    }
  q.region_ids.assign(q.quads.size(), 0);
  return q;
}

static double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

int main() {
  std::printf("bench,hexahedra,nodes,seconds,hexahedra_per_second,cpu_seconds,hexahedra_per_cpu_second,mesh_bytes,"
              "budget_bytes,peak_rss_mb\n");
  struct Case { int nr, nz, M; };
  for (Case c : {Case{25, 40, 100}, Case{50, 100, 200}, Case{100, 250, 400}}) {
    const QuadMesh profile = structured_profile(c.nr, c.nz);
    double best = 1e30, best_cpu = 1e30, first_cpu = 0;
    std::size_t hexes = 0, nodes = 0;
    HexMesh mesh;  // reused: capacity stays, so repeats measure the revolve, not the page faults
    double first = 0;
    for (int rep = 0; rep < 3; ++rep) {
      mesh.nodes.clear();
      mesh.hexes.clear();
      mesh.component_ids.clear();
      mesh.cell_ids.clear();
      mesh.kind_ids.clear();
      const auto t0 = std::chrono::steady_clock::now();
      const double c0 = cpu_seconds();
      revolve_quad_mesh(profile, c.M, Axis{}, mesh);
      const double cpu = cpu_seconds() - c0;
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      best = std::min(best, s);
      best_cpu = std::min(best_cpu, cpu);
      if (rep == 0) first = s, first_cpu = cpu;
      hexes = mesh.hexes.size();
      nodes = mesh.nodes.size();
    }
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    const double mesh_bytes =
        double(mesh.hexes.capacity() * sizeof(Hex) + mesh.nodes.capacity() * sizeof(Vec3)) +
        double(mesh.component_ids.capacity() + mesh.cell_ids.capacity() + mesh.kind_ids.capacity()) * sizeof(std::int32_t);
    const double budget = hexes * (32.0 + 12.0) + nodes * 24.0;
    std::printf("revolve_fresh_memory,%zu,%zu,%.4f,%.0f,%.4f,%.0f,%.0f,%.0f,%.1f\n", hexes, nodes, first, hexes / first,
                first_cpu, hexes / first_cpu, mesh_bytes, budget, ru.ru_maxrss / 1024.0);
    std::printf("revolve_warm,%zu,%zu,%.4f,%.0f,%.4f,%.0f,%.0f,%.0f,%.1f\n", hexes, nodes, best, hexes / best, best_cpu,
                hexes / best_cpu, mesh_bytes, budget, ru.ru_maxrss / 1024.0);
  }
  return 0;
}
