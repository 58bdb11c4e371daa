// Every component's material in (r, z) is covered by regions of the meridian arrangement, also
// where its faces of revolution are interrupted by cyclic or non-axisymmetric zones.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <optional>
#include <cstdlib>
#include <algorithm>
#include <string>
#include <vector>

#include "models/fixtures.h"
#include "models/models.h"
#include "support/test_support.h"
#include "symhex/classify/classify_assembly.h"
#include "symhex/io/read_assembly.h"
#include "symhex/meridian/make_meridian_inputs.h"
#include "symhex/meridian/meridian_arrangement.h"

using namespace symhex;

namespace {

void print_arrangement(const MeridianArrangement& m) {
  for (const auto& c : m.chains) {
    std::printf("chain comp %d face %d partial %d envelope %d: %zu points:", c.component, c.face, c.partial ? 1 : 0, c.envelope ? 1 : 0, c.points.size());
    for (const auto& p : c.points) std::printf(" (%.4g, %.4g)", p.x, p.y);
    std::printf("\n");
  }
  for (const auto& p : m.profiles)
    std::printf("profile comp %d: %zu loops, complete %d, problem '%s'\n", p.component, p.loops.size(), p.complete ? 1 : 0,
                p.problem.c_str());
  for (const auto& f : m.footprints) {
    std::printf("footprint comp %d order %d area %.6g, %zu loops:", f.component, f.order, f.area, f.loops.size());
    for (const auto& L : f.loops) {
      std::printf(" [");
      for (const auto& p : L) std::printf(" (%.4g, %.4g)", p.x, p.y);
      std::printf("]");
    }
    std::printf("\n");
  }
  for (std::size_t r = 0; r < m.regions.size(); ++r) {
    const auto& g = m.regions[r];
    std::printf("region %zu comp %d area %.6g footprints %zu loops %zu\n", r, g.component, g.area, g.footprints.size(),
                g.loops.size());
  }
}

/// 2π ∫∫ r dA over a region (its loops oriented, holes clockwise).
double pappus_volume(const MeridianArrangement& m, const MeridianRegion& g) {
  double moment = 0;
  for (const auto& loop : g.loops)
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Vec2 a = m.vertices[loop[i]], b = m.vertices[loop[(i + 1) % loop.size()]];
      moment += (a.x + b.x) * cross(a, b) / 6.0;
    }
  return 2 * M_PI * moment;
}

/// Every component's material is covered by its regions: the regions revolved hold at least
/// its volume (its solid lies within its revolved envelope) and those outside every footprint
/// (material all round) at most its volume; 1 % for the faceting of bores and rims.
void check_material_covered(const Assembly& a, const MeridianArrangement& m) {
  for (std::size_t c = 0; c < a.components.size(); ++c) {
    double envelope = 0, full = 0;
    for (const auto& g : m.regions)
      if (g.component == static_cast<std::int32_t>(c)) {
        envelope += pappus_volume(m, g);
        if (g.footprints.empty()) full += pappus_volume(m, g);
      }
    const double v = a.components[c].mesh.volume();
    INFO("component " << a.components[c].name << ": volume " << v << ", regions revolved " << envelope
                      << ", outside the footprints " << full);
    CHECK(envelope >= 0.99 * v);
    CHECK(full <= 1.01 * v);
  }
}

Assembly toothed_disc_assembly() {
  Assembly a;
  a.components.push_back(Component{"toothed_disc", "", 0, models::make_toothed_disc(12, 48).mesh});
  return a;
}

}  // namespace

// The flat face between the hub and the teeth is cyclic (its outline runs round the teeth) and
// its image a segment, not an area: without its envelope chain nothing closes the hub, the bore
// and the disc, and the only region is the teeth's footprint (the mcad spur gear's failure).
TEST_CASE("toothed disc: the envelope chain of its cyclic flat face closes the hub and disc region", "[meridian][envelope]") {
  const Assembly a = toothed_disc_assembly();
  const ClassifyResult cls = classify_assembly(a, Axis{}, {}, {});
  const auto inputs = make_meridian_inputs(cls);
  MeridianOptions off;
  off.envelope_chains = false;
  const MeridianArrangement before = build_meridian_arrangement(a, cls.axis, inputs, off);
  int material_outside_footprints = 0;
  for (const auto& g : before.regions) material_outside_footprints += g.component == 0 && g.footprints.empty() ? 1 : 0;
  CHECK(material_outside_footprints == 0);
  const MeridianArrangement m = build_meridian_arrangement(a, cls.axis, inputs);
  int envelope = 0;
  for (const auto& c : m.chains)
    if (c.envelope) {
      ++envelope;
      // z = 6 from the teeth's root (r 20) to the hub (r 18), material below: oriented r decreasing.
      REQUIRE(c.points.size() == 2);
      CHECK(c.points.front().x == Approx(20).margin(1e-6));
      CHECK(c.points.back().x == Approx(18).margin(1e-6));
      CHECK(c.points.front().y == Approx(6).margin(1e-6));
    }
  CHECK(envelope == 1);
  material_outside_footprints = 0;
  for (const auto& g : m.regions) material_outside_footprints += g.component == 0 && g.footprints.empty() ? 1 : 0;
  CHECK(material_outside_footprints == 1);
  check_material_covered(a, m);
  // Not an axisymmetric contact: envelope chains stay out of the interfaces.
  CHECK(m.interfaces.empty());
}

TEST_CASE("mcad spur gear: hub, web and rim are covered by material regions", "[meridian][envelope][real]") {
  const Assembly a = read_assembly({test::shared_data("mcad_spur_gear/spur_gear.stl").string()});
  const ClassifyResult cls = classify_assembly(a, std::nullopt, {}, {});
  const MeridianArrangement m = build_meridian_arrangement(a, cls.axis, make_meridian_inputs(cls));
  // The rim face (z = 10, r 19.13-23.11) and the web face's two rings beside the holes' zone.
  int envelope = 0;
  for (const auto& c : m.chains) envelope += c.envelope ? 1 : 0;
  CHECK(envelope == 3);
  int full = 0;
  for (const auto& g : m.regions) full += g.component == 0 && g.footprints.empty() ? 1 : 0;
  CHECK(full == 2);  // the hub with the bore (r 4-9.5), the rim (r 18.6-23.1)
  check_material_covered(a, m);
}

TEST_CASE("bundled examples: every component's material is covered by regions", "[meridian][envelope]") {
  for (const auto& info : models::bundled_examples()) {
    INFO(info.file);
    const Assembly a = read_assembly({test::bundled_example(info.file).string()});
    const ClassifyResult cls = classify_assembly(a, Axis{}, {}, {});
    const MeridianArrangement m = build_meridian_arrangement(a, cls.axis, make_meridian_inputs(cls));
    check_material_covered(a, m);
  }
}

// Diagnostic: SYMHEX_MERIDIAN_MODEL=<file under ../shared/data> prints chains, footprints, regions.
TEST_CASE("diagnostic: meridian arrangement of a shared model", "[.][diag]") {
  const char* f = std::getenv("SYMHEX_MERIDIAN_MODEL");
  if (!f) return;
  Assembly a;
  if (std::string(f) == "toothed_disc") {  // the fixture, also written to SYMHEX_WRITE_OBJ
    int n = 12, segments = 48;
    models::ToothedDiscParams p;
    if (const char* e = std::getenv("SYMHEX_DISC")) std::sscanf(e, "%d %d %d %lf %lf", &n, &segments, &p.root_facets, &p.hub_radius, &p.root_radius);
    a.components.push_back(Component{"toothed_disc", "", 0, models::make_toothed_disc(n, segments, p).mesh});
    if (const char* out = std::getenv("SYMHEX_WRITE_OBJ")) models::write_obj(out, a.components);
  } else {
    a = read_assembly({f[0] == '/' ? std::string(f) : test::shared_data(f).string()});
  }
  const ClassifyResult cls = classify_assembly(a, std::nullopt, {}, {});
  const MeridianArrangement m = build_meridian_arrangement(a, cls.axis, make_meridian_inputs(cls));
  const CylindricalFrame frame(cls.axis);
  for (std::size_t c = 0; c < a.components.size(); ++c) {
    const auto& cs = cls.components[c];
    const auto& mesh = a.components[c].mesh;
    std::vector<double> rlo(cs.faces.size(), 1e300), rhi(cs.faces.size(), -1e300), zlo(cs.faces.size(), 1e300),
        zhi(cs.faces.size(), -1e300);
    std::vector<int> nt(cs.faces.size(), 0);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      const int f = cs.triangle_face[t];
      ++nt[f];
      for (int k = 0; k < 3; ++k) {
        const Cylindrical q = frame.to_cylindrical(mesh.vertices[mesh.triangles[t][k]]);
        rlo[f] = std::min(rlo[f], q.r), rhi[f] = std::max(rhi[f], q.r), zlo[f] = std::min(zlo[f], q.z),
        zhi[f] = std::max(zhi[f], q.z);
      }
    }
    for (const auto& f : cs.faces)
      if (f.group < 0 || f.instance == 0)
        std::printf("face %d %s group %d area %.4g tris %d r [%.4g, %.4g] z [%.4g, %.4g] full %d\n", f.id, to_string(f.cls),
                    f.group, f.area, nt[f.id], rlo[f.id], rhi[f.id], zlo[f.id], zhi[f.id], f.full_extent ? 1 : 0);
    for (const auto& f : cs.faces)
      if (f.group < 0 || f.instance == 0)
        for (const auto& L : f.loops)
          std::printf("  face %d loop: %s, %d vertices, r [%.4g, %.4g] z [%.4g, %.4g] winding %.3g\n", f.id, L.reason.c_str(),
                      L.vertices, L.r_min, L.r_max, L.z_min, L.z_max, L.winding);
    for (const auto& g : cs.groups)
      std::printf("group %d order %d faces %zu r [%.4g, %.4g] z [%.4g, %.4g]\n", g.id, g.order, g.faces.size(), g.r_min,
                  g.r_max, g.z_min, g.z_max);
  }
  print_arrangement(m);
}
