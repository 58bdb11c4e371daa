// The interface stage (issue 7): on the bundled engine5 and on procedural lug/casing contacts
// of about 1e4, 5e4 and 2e5 contact triangles; the predicate path, the Nef path on the sector
// zone, and CGAL PMP::corefine of the two whole meshes, side by side. Each method runs in a
// forked child; the child resets its peak RSS (/proc/self/clear_refs "5") and reports
// extra_mb = VmHWM at the end − VmRSS at the start: the method's own memory (peak_mb, the
// child's ru_maxrss, includes the pages inherited from the parent).
//
// CSV on stdout: case,triangles,contact_triangles,method,seconds,cpu_seconds,peak_mb,baseline_mb,extra_mb,area,note
// (cpu_seconds: the child's user + system time over the method, getrusage: less sensitive to
// the load of a shared machine than the wall-clock seconds)
// Usage: bench_interfaces [--quick | --profile lugs_1e4|lugs_5e4|lugs_2e5|engine5 [nef]]   (--quick: the 1e4
// case and engine5 only; --profile: the stage of one case in this process, for perf: the predicate path, or
// with `nef` the default method, predicates + Nef; --dump CASE [nef]: every field of the result, %.17g, for
// comparing two builds; `whole` after CASE: use_zone_symmetry, merge_coplanar_facets and clip_zone_submesh false,
// session 5's algorithm; `wholeclip`: clip_zone_submesh false only, each side's whole mesh clipped to the Nef zone;
// --dump prints `clip_fallbacks i j n` per Nef interface: sides whose local clip failed (no Nef then);
// `nefref` after CASE: planar_contact false, the exact contact by Nef_polyhedron_3 as before session 8; --dump prints
// `exact_contact i j planar|nef` per exact interface: which of the two computed it)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Surface_mesh.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>

#include "models/models.h"
#include "symhex/classify/classify_assembly.h"
#include "symhex/interfaces/find_interfaces.h"
#include "symhex/meridian/make_meridian_inputs.h"

using namespace symhex;
namespace m = symhex::models;

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

long rss_kb() {
  FILE* f = std::fopen("/proc/self/status", "r");
  if (!f) return 0;
  char line[256];
  long kb = 0;
  while (std::fgets(line, sizeof line, f))
    if (std::strncmp(line, "VmRSS:", 6) == 0) kb = std::atol(line + 6);
  std::fclose(f);
  return kb;
}

long status_kb(const char* key) {
  FILE* f = std::fopen("/proc/self/status", "r");
  if (!f) return 0;
  char line[256];
  long kb = 0;
  const std::size_t n = std::strlen(key);
  while (std::fgets(line, sizeof line, f))
    if (std::strncmp(line, key, n) == 0) kb = std::atol(line + n);
  std::fclose(f);
  return kb;
}

double cpu_now() {
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_utime.tv_sec + ru.ru_stime.tv_sec + 1e-6 * (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

struct Measured {
  double seconds = -1, value = 0;
  long peak_kb = 0;
  bool ok = false;
  double extra_kb = -1;
  double cpu_seconds = -1;
};

// Runs fn in a child; fn returns {seconds, value}.
Measured in_child(const std::function<std::pair<double, double>()>& fn) {
  int fds[2];
  if (pipe(fds) != 0) return {};
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    double out[4] = {-1, 0, -1, -1};
    if (FILE* c = std::fopen("/proc/self/clear_refs", "w")) {  // reset VmHWM to the current RSS
      std::fputs("5", c);
      std::fclose(c);
    }
    const long rss0 = status_kb("VmRSS:");
    try {
      const double cpu0 = cpu_now();
      const auto r = fn();
      out[3] = cpu_now() - cpu0;
      out[0] = r.first;
      out[1] = r.second;
      out[2] = static_cast<double>(status_kb("VmHWM:") - rss0);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_interfaces: %s\n", e.what());
    }
    if (write(fds[1], out, sizeof out) != sizeof out) _exit(2);
    _exit(0);
  }
  close(fds[1]);
  double in[4] = {-1, 0, -1, -1};
  Measured m;
  m.ok = read(fds[0], in, sizeof in) == sizeof in && in[0] >= 0;
  close(fds[0]);
  int status = 0;
  struct rusage ru;
  wait4(pid, &status, 0, &ru);
  m.seconds = in[0];
  m.value = in[1];
  m.extra_kb = in[2];
  m.cpu_seconds = in[3];
  m.peak_kb = ru.ru_maxrss;
  return m;
}

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void to_mesh(const TriangleMesh& t, Mesh& out) {
  std::vector<Mesh::Vertex_index> v;
  for (const Vec3& p : t.vertices) v.push_back(out.add_vertex(K::Point_3(p.x, p.y, p.z)));
  for (const auto& f : t.triangles) out.add_face(v[f[0]], v[f[1]], v[f[2]]);
}

// A hub with 10 lugs (half the turn) whose tips touch a casing bore (r 50): identical facets.
std::vector<Component> lug_contact(int div, int nz) { return m::make_lug_contact(div, nz).components; }

void bench_case(const std::string& name, const std::vector<Component>& comps) {
  Assembly a;
  a.components = comps;
  const auto t0 = std::chrono::steady_clock::now();
  const ClassifyResult cls = classify_assembly(a, Axis{});
  const double t_classify = seconds(t0);
  const auto t1 = std::chrono::steady_clock::now();
  const MeridianArrangement arr = build_meridian_arrangement(a, cls.axis, make_meridian_inputs(cls));
  const double t_meridian = seconds(t1);
  const long base = rss_kb();
  // Contact triangles (cheap predicate run in the parent, for the column).
  InterfaceOptions po;
  po.method = InterfaceMethod::kPredicates;
  const InterfaceResult probe = find_interfaces(a, cls, arr, po);
  const long long contact = probe.contact_triangles;
  double area3d = 0;
  for (const auto& i : probe.interfaces)
    if (i.method != "meridian") area3d += i.area;
  const std::size_t tris = a.triangle_count();
  auto row = [&](const char* method, const Measured& r, const std::string& note) {
    std::printf("%s,%zu,%lld,%s,%.4f,%.4f,%.1f,%.1f,%.1f,%.8g,%s\n", name.c_str(), tris, contact, method, r.seconds, r.cpu_seconds,
                r.peak_kb / 1024.0, base / 1024.0, r.extra_kb / 1024.0, r.value, note.c_str());
    std::fflush(stdout);
  };
  row("classify", {t_classify, 0, 0, true, -1, -1}, "not part of the stage");
  row("meridian", {t_meridian, 0, 0, true, -1, -1}, "not part of the stage");
  // One find_interfaces run in a forked child: its seconds and the 3D interfaces' area.
  auto timed_stage = [&](const InterfaceOptions& o, bool print_split) {
    return in_child([&] {
      const auto s = std::chrono::steady_clock::now();
      const InterfaceResult r = find_interfaces(a, cls, arr, o);
      double area = 0;
      for (const auto& i : r.interfaces)
        if (i.method != "meridian") area += i.area;
      const double total = seconds(s);
      if (print_split)
        std::fprintf(stderr, "%s: nef %.4f s, predicates %.4f s\n", name.c_str(), r.seconds_nef, r.seconds_predicates);
      return std::make_pair(total, area);
    });
  };
  row("stage_predicates", timed_stage(po, false),
      "find_interfaces, predicate path only (zone symmetry on, the default options otherwise)");
  row("stage_nef", timed_stage(InterfaceOptions{}, true),
      "find_interfaces, the default: predicates + the exact contact on the master sector zone (planar patches)");
  InterfaceOptions nef_polyhedra;
  nef_polyhedra.planar_contact = false;
  row("stage_nef_polyhedra", timed_stage(nef_polyhedra, false),
      "find_interfaces, predicates + Nef_polyhedron_3 on the master sector zone (planar_contact = false, session 7)");
  InterfaceOptions whole_clip;
  whole_clip.clip_zone_submesh = false;
  whole_clip.planar_contact = false;  // the clip is the Nef path's
  row("stage_nef_whole_clip", timed_stage(whole_clip, false),
      "find_interfaces, predicates + Nef, clip_zone_submesh = false, planar_contact = false (both whole meshes clipped to the zone, session 6)");
  InterfaceOptions whole;
  whole.use_zone_symmetry = false;
  row("stage_nef_whole_turn", timed_stage(whole, false),
      "find_interfaces, the default with use_zone_symmetry = false (the pair test on the whole turn)");
  whole.merge_coplanar_facets = false;
  whole.clip_zone_submesh = false;
  whole.planar_contact = false;
  row("stage_nef_session5", timed_stage(whole, false),
      "find_interfaces, predicates + Nef, zone symmetry, coplanar merge, local clip and planar contact off (session 5's algorithm)");
  row("corefine", in_child([&] {
        Mesh ma, mb;
        double area = 0;
        const auto s = std::chrono::steady_clock::now();
        for (std::size_t i = 0; i < comps.size(); ++i)
          for (std::size_t j = i + 1; j < comps.size(); ++j) {
            ma.clear();
            mb.clear();
            to_mesh(comps[i].mesh, ma);
            to_mesh(comps[j].mesh, mb);
            CGAL::Polygon_mesh_processing::corefine(ma, mb);
          }
        return std::make_pair(seconds(s), area);
      }),
      "PMP::corefine of every pair of whole meshes (no area extracted)");
  (void)area3d;
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::string(argv[1]) == "--quick";
  // --profile CASE [nef]: only the stage of one case, in this process (for perf).
  // --dump CASE [nef]: the whole result, every double as %.17g (results identical between builds).
  if (argc > 2 && (std::string(argv[1]) == "--profile" || std::string(argv[1]) == "--dump")) {
    const bool dump = std::string(argv[1]) == "--dump";
    const std::string c = argv[2];
    bool nef = false, whole = false, whole_clip = false, nef_reference = false;
    for (int k = 3; k < argc; ++k) {
      nef_reference = nef_reference || std::string(argv[k]) == "nefref";
      nef = nef || std::string(argv[k]) == "nef";
      whole = whole || std::string(argv[k]) == "whole";
      whole_clip = whole_clip || std::string(argv[k]) == "wholeclip";
    }
    const auto comps = c == "engine5"    ? m::build_example("engine5.obj")
                       : c == "lugs_2e5" ? lug_contact(720, 92)
                       : c == "lugs_1e4" ? lug_contact(180, 18)
                                         : lug_contact(360, 46);
    Assembly a;
    a.components = comps;
    const ClassifyResult cls = classify_assembly(a, Axis{});
    const MeridianArrangement arr = build_meridian_arrangement(a, cls.axis, make_meridian_inputs(cls));
    InterfaceOptions po;
    po.method = nef ? InterfaceMethod::kNef : InterfaceMethod::kPredicates;
    po.use_zone_symmetry = !whole;
    po.merge_coplanar_facets = !whole;
    po.clip_zone_submesh = !whole && !whole_clip;
    po.planar_contact = !whole && !nef_reference;
    const double c0 = cpu_now();
    InterfaceResult r = find_interfaces(a, cls, arr, po);
    double area = 0;
    for (const auto& i : r.interfaces)
      if (i.method != "meridian") area += i.area;
    const double cpu = cpu_now() - c0;
    if (dump) {
      // The whole turn's pieces (a symmetry-restricted zone holds one window's), so dumps of
      // both modes and of older builds compare; window orders on their own lines.
      complete_contact_pieces(a, cls, r);
      for (const auto& i : r.interfaces)
        if (i.window_order > 0) std::printf("window %d %d order %d\n", i.components[0], i.components[1], i.window_order);
      // Sides whose Nef zone was clipped whole (the local clip failed a check); absent in older builds.
      for (const auto& i : r.interfaces)
        if (i.area_nef >= 0)
          std::printf("clip_fallbacks %d %d %d\n", i.components[0], i.components[1], i.nef_clip_fallbacks);
      // Which path computed the exact contact (absent in older builds).
      for (const auto& i : r.interfaces)
        if (i.area_nef >= 0)
          std::printf("exact_contact %d %d %s\n", i.components[0], i.components[1], i.nef_polyhedra ? "nef" : "planar");
      std::printf("tolerance %.17g contact_triangles %lld\n", r.contact_tolerance_abs,
                  static_cast<long long>(r.contact_triangles));
      for (const auto& i : r.interfaces) {
        std::printf("interface %d %d %s %s order %d sides %d %d exact %d dev %.17g area %.17g pred %.17g nef %.17g "
                    "theta0 %.17g gap %d patches %d loops %d imprinted %d %d nef_facets %lld\n",
                    i.components[0], i.components[1], i.cls.c_str(), i.method.c_str(), i.order, i.side_orders[0],
                    i.side_orders[1], i.exact ? 1 : 0, i.max_deviation_abs, i.area, i.area_predicates, i.area_nef,
                    i.theta0_rad, i.theta0_in_gap ? 1 : 0, i.patches_per_sector, i.loops_per_sector,
                    i.imprinted_faces[0], i.imprinted_faces[1], static_cast<long long>(i.nef_facets));
        for (int s = 0; s < 2; ++s) {
          std::printf("  faces%d", s);
          for (int f : i.faces[s]) std::printf(" %d", f);
          std::printf("\n");
        }
        for (const auto& c : i.imprints) {
          std::printf("  imprint closed %d cut %d:", c.closed ? 1 : 0, c.on_sector_cut ? 1 : 0);
          for (const Vec3& v : c.points) std::printf(" %.17g,%.17g,%.17g", v.x, v.y, v.z);
          std::printf("\n");
        }
      }
      for (const auto& p : r.pieces) {
        std::printf("piece %d %d %d:", p.interface, p.component, p.triangle);
        for (const Vec3& v : p.polygon) std::printf(" %.17g,%.17g,%.17g", v.x, v.y, v.z);
        std::printf("\n");
      }
      for (const auto& n : r.notes) std::printf("note %s\n", n.c_str());
      return 0;
    }
    std::printf("%s: %s stage %.4f cpu s (predicates %.4f s, nef %.4f s wall), %lld contact triangles, area %.8g\n",
                c.c_str(), nef ? "predicates + Nef" : "predicate", cpu, r.seconds_predicates, r.seconds_nef,
                static_cast<long long>(r.contact_triangles), area);
    return 0;
  }
  std::printf("case,triangles,contact_triangles,method,seconds,cpu_seconds,peak_mb,baseline_mb,extra_mb,area,note\n");
  bench_case("engine5", m::build_example("engine5.obj"));
  bench_case("lugs_1e4", lug_contact(180, 18));
  if (!quick) {
    bench_case("lugs_5e4", lug_contact(360, 46));
    bench_case("lugs_2e5", lug_contact(720, 92));
  }
  return 0;
}
