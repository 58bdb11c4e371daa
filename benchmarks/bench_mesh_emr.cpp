// mesh_emr figures (issue 9 item 6). Prints two CSV blocks on stdout.
//
// (1) Revolve + pattern throughput on one core without I/O (the functions are single-threaded):
//       bench,hexahedra,nodes,seconds,hexahedra_per_second,cpu_seconds,hexahedra_per_cpu_second,
//       bytes_per_hex,bytes_per_node,budget_bytes_per_hex,within_budget,peak_rss_mb
//     revolve_fresh    revolve_quad_mesh_phase of a structured profile through a full turn of
//                      M = 240 divisions into a new mesh (the kernel's first-touch page faults
//                      of the result included)
//     revolve_warm     the same into a mesh whose vectors keep their capacity
//     sector_pattern   one sector of M/24 divisions revolved, then pattern_hex_mesh x 24 sharing
//                      the periodic nodes (sector_periodic_nodes): the same nodes as revolve_fresh
//     Seconds (wall) and CPU seconds (the process's user + system time, page faults included:
//     the figure that does not depend on how many other processes share the core) are each
//     the best of the repeats. bytes_per_hex = allocated connectivity (32 B) +
//     ids (3 x 4 B) per hex, bytes_per_node = allocated coordinates per node (capacity, not
//     size); the budget is 32 B per hex + 24 B per node + 12 B of ids per hex (issue 9).
//     peak_rss_mb is the process's high-water mark so far (getrusage).
// (2) The whole `symhex mesh` on the five-component engine5 assembly, per stage and intent:
//       pipeline,intent,stage,seconds,status
//     the stages of its report.json `timings` plus `wall` (the whole command). When the mesh
//     fails, the status says so with symhex's message, and the stages up to the failure are
//     those of `symhex decompose` on the same input (read, classify, meridian, decompose).
//
// usage: bench_mesh_emr [--hexes N[,N...]] [--repeats R] [--symhex BINARY] [--input FILE.obj]
//                       [--no-pipeline] [--no-throughput]
//   --hexes    target hex counts of the throughput cases (default 1e6,4e6,16e6: the largest
//              holds about 1.1 GB; about 44 B per hex + 24 B per node are alive at a time)
//   --repeats  repeats per case (default 3)
//   --symhex   default <this program's folder>/symhex
//   --input    default <build>/examples/engine5.obj
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "symhex/sweep/revolve_quad_mesh.h"

using namespace symhex;

namespace {

constexpr int kDivisions = 240;  // M: a multiple of the 24 sectors
constexpr int kSectors = 24;

QuadMesh structured_profile(int nr, int nz) {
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

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

/// Best wall and CPU seconds over repeats.
struct Best {
  double wall = 1e30, cpu = 1e30;
  template <class F>
  void measure(F&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    f();
    cpu = std::min(cpu, cpu_seconds() - c0);
    wall = std::min(wall, seconds_since(t0));
  }
};

double peak_rss_mb() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss / 1024.0;
}

void print_row(const char* name, const HexMesh& m, const Best& b) {
  const double ids = double(m.component_ids.capacity() + m.cell_ids.capacity() + m.kind_ids.capacity()) *
                     sizeof(std::int32_t);
  const double hb = (double(m.hexes.capacity() * sizeof(Hex)) + ids) / m.hexes.size();
  const double nb = double(m.nodes.capacity() * sizeof(Vec3)) / m.nodes.size();
  const double budget_hex = 32.0 + 12.0, budget_node = 24.0;
  std::printf("%s,%zu,%zu,%.4f,%.4g,%.4f,%.4g,%.1f,%.1f,%.0f,%s,%.0f\n", name, m.hexes.size(), m.nodes.size(),
              b.wall, m.hexes.size() / b.wall, b.cpu, m.hexes.size() / b.cpu, hb, nb, budget_hex, hb <= budget_hex && nb <= budget_node ? "yes" : "no",
              peak_rss_mb());
  std::fflush(stdout);
}

void clear_keeping_capacity(HexMesh& m) {
  m.nodes.clear();
  m.hexes.clear();
  m.component_ids.clear();
  m.cell_ids.clear();
  m.kind_ids.clear();
}

void run_throughput(const std::vector<double>& targets, int repeats) {
  std::printf("bench,hexahedra,nodes,seconds,hexahedra_per_second,cpu_seconds,hexahedra_per_cpu_second,bytes_per_hex,"
              "bytes_per_node,budget_bytes_per_hex,within_budget,peak_rss_mb\n");
  const Axis axis;
  for (double target : targets) {
    // nr x 2nr quads revolved through M divisions: about `target` hexes.
    const int nr = std::max(2, static_cast<int>(std::lround(std::sqrt(target / kDivisions / 2.0))));
    const QuadMesh profile = structured_profile(nr, 2 * nr);
    Best fresh, warm, pattern;
    {
      HexMesh kept;
      for (int rep = 0; rep < repeats; ++rep) {
        HexMesh m;  // a new mesh each time: allocation and first touch are part of the figure
        fresh.measure([&] { revolve_quad_mesh_phase(profile, kDivisions, 0.0, 0, kDivisions, axis, m); });
        if (rep + 1 == repeats) kept = std::move(m);
      }
      print_row("revolve_fresh", kept, fresh);
      for (int rep = 0; rep < repeats; ++rep) {
        clear_keeping_capacity(kept);
        warm.measure([&] { revolve_quad_mesh_phase(profile, kDivisions, 0.0, 0, kDivisions, axis, kept); });
      }
      print_row("revolve_warm", kept, warm);
    }
    {
      HexMesh kept;
      for (int rep = 0; rep < repeats; ++rep) {
        HexMesh m;
        pattern.measure([&] {
          revolve_quad_mesh_phase(profile, kDivisions, 0.0, 0, kDivisions / kSectors, axis, m);
          pattern_hex_mesh(m, kSectors, axis, sector_periodic_nodes(0, m.nodes.size(), kDivisions / kSectors));
        });
        if (rep + 1 == repeats) kept = std::move(m);
      }
      print_row("sector_pattern", kept, pattern);
    }
  }
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string last_line(const std::string& text) {
  std::string line, last;
  std::istringstream in(text);
  while (std::getline(in, line, '\n')) {
    const auto cr = line.find_last_of('\r');
    if (cr != std::string::npos) line = line.substr(cr + 1);
    if (line.find_first_not_of(" \t") != std::string::npos) last = line;
  }
  std::replace(last.begin(), last.end(), ',', ';');  // one CSV field
  return last;
}

std::string quote(const std::string& s) { return "'" + s + "'"; }

/// Runs `symhex <command> input --out dir --quiet`; returns the exit status, stderr in `err`.
int run_symhex(const std::string& symhex, const std::string& command, const std::string& input,
               const std::vector<std::string>& extra, const std::filesystem::path& out, std::string& err, double& wall) {
  std::filesystem::remove_all(out);
  std::filesystem::create_directories(out.parent_path());
  const auto err_file = out.string() + ".stderr";
  std::string cmd = quote(symhex) + " " + command + " " + quote(input);
  for (const auto& e : extra) cmd += " " + e;
  cmd += " --quiet --out " + quote(out.string()) + " > /dev/null 2> " + quote(err_file);
  const auto t0 = std::chrono::steady_clock::now();
  const int status = std::system(cmd.c_str());
  wall = seconds_since(t0);
  err = read_text(err_file);
  std::filesystem::remove(err_file);
  return status;
}

void print_timings(const char* intent, const std::filesystem::path& report, const char* status) {
  const nlohmann::ordered_json rep = nlohmann::ordered_json::parse(read_text(report));  // stages in run order
  for (auto it = rep["timings"].begin(); it != rep["timings"].end(); ++it)
    if (it.value().is_number())
      std::printf("pipeline,%s,%s,%.4f,%s\n", intent, it.key().c_str(), it.value().get<double>(), status);
}

int run_pipeline(const std::string& symhex, const std::string& input) {
  std::printf("pipeline,intent,stage,seconds,status\n");
  const auto base = std::filesystem::temp_directory_path() / "symhex_bench_mesh_emr";
  int failures = 0;
  for (const char* intent : {"fine", "coarse"}) {
    const auto out = base / intent;
    std::string err;
    double wall = 0;
    const int status = run_symhex(symhex, "mesh", input, {"--intent", intent}, out, err, wall);
    if (status == 0 && std::filesystem::exists(out / "report.json")) {
      print_timings(intent, out / "report.json", "ok");
      const nlohmann::json rep = nlohmann::json::parse(read_text(out / "report.json"));
      std::printf("pipeline,%s,wall,%.4f,ok\n", intent, wall);
      std::printf("pipeline,%s,hexahedra,%zu,ok\npipeline,%s,nodes,%zu,ok\n", intent,
                  rep["mesh"]["hexahedra"].get<std::size_t>(), intent, rep["mesh"]["nodes"].get<std::size_t>());
      if (rep["mesh"].contains("unmeshed_cells"))
        std::printf("pipeline,%s,unmeshed_cells,%zu,ok\n", intent, rep["mesh"]["unmeshed_cells"].size());
      continue;
    }
    ++failures;
    const std::string why = "mesh failed after " + std::to_string(wall) + " s: " + last_line(err);
    std::printf("pipeline,%s,wall,%.4f,%s\n", intent, wall, why.c_str());
    // The stages up to the failure, from the decomposition alone.
    const auto dec = base / (std::string(intent) + "_decompose");
    std::string derr;
    double dwall = 0;
    if (run_symhex(symhex, "decompose", input, {"--intent", intent}, dec, derr, dwall) == 0 &&
        std::filesystem::exists(dec / "report.json"))
      print_timings(intent, dec / "report.json", "from symhex decompose (mesh failed)");
    else
      std::printf("pipeline,%s,decompose,,decompose failed too: %s\n", intent, last_line(derr).c_str());
  }
  std::fflush(stdout);
  return failures;
}

std::vector<double> parse_targets(const std::string& text) {
  std::vector<double> v;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ',')) {
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    if (end == item.c_str() || *end != '\0' || !(x >= 1000)) {
      std::fprintf(stderr, "bench_mesh_emr: --hexes '%s': expected numbers >= 1000\n", text.c_str());
      std::exit(2);
    }
    v.push_back(x);
  }
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path exe = std::filesystem::absolute(argv[0]).parent_path();
  std::vector<double> targets{1e6, 4e6, 16e6};
  int repeats = 3;
  std::string symhex = (exe / "symhex").string();
  std::string input = (exe.parent_path() / "examples" / "engine5.obj").string();
  bool pipeline = true, throughput = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_mesh_emr: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--hexes") targets = parse_targets(value());
    else if (a == "--repeats") repeats = std::max(1, std::atoi(value().c_str()));
    else if (a == "--symhex") symhex = value();
    else if (a == "--input") input = value();
    else if (a == "--no-pipeline") pipeline = false;
    else if (a == "--no-throughput") throughput = false;
    else {
      std::fprintf(stderr,
                   "usage: bench_mesh_emr [--hexes N[,N...]] [--repeats R] [--symhex BINARY] [--input FILE] "
                   "[--no-pipeline] [--no-throughput]\n");
      return 2;
    }
  }
  if (throughput) run_throughput(targets, repeats);
  if (!pipeline) return 0;
  if (!std::filesystem::exists(symhex) || !std::filesystem::exists(input)) {
    std::fprintf(stderr, "bench_mesh_emr: %s or %s missing: whole-pipeline rows skipped\n", symhex.c_str(),
                 input.c_str());
    return 0;
  }
  return run_pipeline(symhex, input) ? 1 : 0;
}
