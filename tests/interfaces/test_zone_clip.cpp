// The local zone clip of the Nef path (InterfaceOptions::clip_zone_submesh, clip_zone_locally
// in nef_contact.cpp): from the triangles meeting the zone's prism instead of PMP::clip of the
// whole mesh. It gives closed solids (a cube against a box and a wedge prism: the closed-form
// volume and area), while PMP::clip with do_not_modify on the prism (the whole-mesh path) gives
// the open surface of the mesh inside the prism only (its volume is not the solid's); on
// hub_casing, discs_c10_c4, engine5 and the lug contact the Nef interfaces are the same (area_nef
// bit for bit, imprints, patches, loops) and no local clip fails. A local clip that fails a check
// gives the zone no Nef (an error path: the predicate result is kept), never the open surface.
// (The Nef path is asked for explicitly: by default the planar path computes the exact contact.)
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "interfaces/interfaces_detail.h"
#include "models/models.h"
#include "support/test_support.h"
#include "symhex/classify/classify_assembly.h"
#include "symhex/core/axis.h"
#include "symhex/interfaces/find_interfaces.h"
#include "symhex/io/read_assembly.h"
#include "symhex/meridian/make_meridian_inputs.h"

using namespace symhex;
namespace m = symhex::models;

namespace {

Assembly bundled(const char* name) { return read_assembly({test::bundled_example(name).string()}); }

// The bench's lug contact: a hub with 10 lugs whose tips touch a casing bore (r 50).
Assembly lug_contact(int div, int nz) { return m::make_lug_contact(div, nz); }

// Runs the stage with the local clip and with the whole-mesh clip; every Nef interface equal.
// Then both clips of each side compared on a zone per interface: the master sector over the
// imprint's (r, z) box grown by twice the tolerance. Returns the Nef interfaces seen.
int check_clips(const Assembly& a) {
  const ClassifyResult cls = classify_assembly(a, Axis{});
  const MeridianArrangement arr = build_meridian_arrangement(a, cls.axis, make_meridian_inputs(cls));
  InterfaceOptions o;
  o.planar_contact = false;  // the clips are the Nef path's
  const InterfaceResult local = find_interfaces(a, cls, arr, o);
  o.clip_zone_submesh = false;
  const InterfaceResult whole = find_interfaces(a, cls, arr, o);
  REQUIRE(local.interfaces.size() == whole.interfaces.size());
  const CylindricalFrame frame(cls.axis);
  const double tol = local.contact_tolerance_abs;
  int nef = 0;
  for (std::size_t k = 0; k < local.interfaces.size(); ++k) {
    const Interface3D& x = local.interfaces[k];
    const Interface3D& y = whole.interfaces[k];
    CHECK(x.method == y.method);
    CHECK(x.area == y.area);
    CHECK(x.area_nef == y.area_nef);  // exact arithmetic on the same solids
    CHECK(x.nef_facets >= y.nef_facets);  // the closed solids add the prism's faces
    CHECK(x.patches_per_sector == y.patches_per_sector);
    CHECK(x.loops_per_sector == y.loops_per_sector);
    CHECK(x.imprinted_faces == y.imprinted_faces);
    REQUIRE(x.imprints.size() == y.imprints.size());
    for (std::size_t c = 0; c < x.imprints.size(); ++c) CHECK(x.imprints[c].points == y.imprints[c].points);
    CHECK(y.nef_clip_fallbacks == 0);
    if (x.method != "nef") continue;
    ++nef;
    CHECK(x.nef_clip_fallbacks == 0);
    detail::NefZone z;
    z.a = &a.components[x.components[0]].mesh;
    z.b = &a.components[x.components[1]].mesh;
    z.origin = frame.axis().point;
    z.e_x = frame.e_x();
    z.e_y = frame.e_y();
    z.e_z = frame.e_z();
    z.theta0 = x.theta0_rad;
    z.alpha = x.order > 1 ? 2 * M_PI / x.order : 2 * M_PI;
    double r0 = 1e300, r1 = -1e300, z0 = 1e300, z1 = -1e300;
    for (const ImprintCurve& c : x.imprints)
      for (const Vec2& p : c.rz) {
        r0 = std::min(r0, p.x);
        r1 = std::max(r1, p.x);
        z0 = std::min(z0, p.y);
        z1 = std::max(z1, p.y);
      }
    REQUIRE(r0 <= r1);
    z.r0 = std::max(0.0, r0 - 2 * tol);
    z.r1 = r1 + 2 * tol;
    z.z0 = z0 - 2 * tol;
    z.z1 = z1 + 2 * tol;
    const detail::ZoneClipComparison c = detail::compare_zone_clips(z);
    INFO(a.components[x.components[0]].name << " - " << a.components[x.components[1]].name << ": " << c.problem);
    for (int s = 0; s < 2; ++s) {
      CHECK(c.local_ok[s]);
      CHECK(c.faces_local[s] > c.faces_whole[s]);  // closed: the prism's faces inside the solid added
      CHECK(c.volume_local[s] > 0);
      CHECK(c.area_local[s] > c.area_whole[s]);
    }
  }
  return nef;
}

}  // namespace

TEST_CASE("local zone clip: hub_casing gives closed zone solids and the whole-mesh clip's Nef interface", "[interfaces]") {
  CHECK(check_clips(bundled("hub_casing.obj")) >= 1);
}

TEST_CASE("local zone clip: discs_c10_c4 gives closed zone solids and the whole-mesh clip's Nef interface",
          "[interfaces][slow]") {
  CHECK(check_clips(bundled("discs_c10_c4.obj")) >= 1);
}

TEST_CASE("local zone clip: engine5 gives closed zone solids and the whole-mesh clip's Nef interfaces",
          "[interfaces][slow]") {
  CHECK(check_clips(bundled("engine5.obj")) >= 1);
}

TEST_CASE("local zone clip: lug tips on a casing bore give closed zone solids and the whole-mesh clip's Nef interface",
          "[interfaces]") {
  CHECK(check_clips(lug_contact(180, 18)) == 1);
}

TEST_CASE("local zone clip of a cube: a box and a wedge prism give the closed-form solids", "[interfaces]") {
  TriangleMesh cube;
  for (int i = 0; i < 8; ++i) cube.vertices.push_back({(i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0});
  cube.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  detail::NefZone z;
  z.a = &cube;
  z.b = &cube;
  z.origin = {0, 0, 0};
  z.e_x = {1, 0, 0};
  z.e_y = {0, 1, 0};
  z.e_z = {0, 0, 1};
  z.theta0 = 0.1;
  z.r0 = 0.2;
  z.r1 = 0.5 / 1.01;  // the box prism's half width is 1.01 r1 = 0.5
  z.z0 = 0;
  z.z1 = 2;
  z.alpha = 7;  // ≥ 2π: the box [-0.5, 0.5]² × [0, 2]; ∩ cube = [-0.5, 0.5]² × [0, 1]
  detail::ZoneClipComparison c = detail::compare_zone_clips(z);
  INFO(c.problem);
  REQUIRE(c.local_ok[0]);
  CHECK(c.volume_local[0] == Approx(1).epsilon(1e-14));
  CHECK(c.area_local[0] == Approx(6).epsilon(1e-14));
  CHECK(c.area_whole[0] == Approx(1).epsilon(1e-14));  // PMP::clip, do_not_modify: the cube's face only
  z.alpha = 0.6;  // the wedge θ ∈ [0.1, 0.7], r from 0.2 to r1 / cos(0.3), z from 0 to 1 inside the cube
  c = detail::compare_zone_clips(z);
  REQUIRE(c.local_ok[0]);
  const double ro = z.r1 / std::cos(0.3);
  CHECK(c.volume_local[0] == Approx(0.5 * std::sin(0.6) * (ro * ro - 0.04)).epsilon(1e-12));
}

TEST_CASE("local zone clip failing a check: the zone gets no Nef, with the reason", "[interfaces]") {
  TriangleMesh cube;
  for (int i = 0; i < 8; ++i) cube.vertices.push_back({(i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0});
  cube.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  detail::NefZone z;
  z.a = &cube;
  z.b = &cube;
  z.origin = {0, 0, 0};
  z.e_x = {1, 0, 0};
  z.e_y = {0, 1, 0};
  z.e_z = {0, 0, 1};
  z.r1 = 0.5 / 1.01;
  z.alpha = 7;
  z.z0 = -1;  // the prism's bottom on the cube's bottom face: only that face is in the prism
  z.z1 = 0.5;
  const detail::NefContact c = detail::compute_nef_contact(z);
  INFO(c.problem);
  CHECK_FALSE(c.ok);
  CHECK(c.clip_fallbacks == 1);
  CHECK(c.problem.rfind("the local zone clip failed: ", 0) == 0);
  CHECK(c.problem == "the local zone clip failed: " + c.fallback_reason);
  CHECK(c.fallback_reason == "no face of the submesh lies inside the prism");
  z.clip_submesh = false;  // the reference: the whole mesh's surface inside the prism, no check
  const detail::NefContact w = detail::compute_nef_contact(z);
  CHECK(w.ok);
  CHECK(w.clip_fallbacks == 0);
}

TEST_CASE("has_closed_edges: a closed mesh, one with a hole, one with a flipped triangle", "[interfaces]") {
  TriangleMesh tet;
  tet.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tet.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  CHECK(detail::has_closed_edges(tet));
  TriangleMesh open = tet;
  open.triangles.pop_back();
  CHECK_FALSE(detail::has_closed_edges(open));
  TriangleMesh flipped = tet;
  flipped.triangles[3] = {0, 2, 3};
  CHECK_FALSE(detail::has_closed_edges(flipped));
}
