// ../shared/data/presse_asm (16 solids of a screw press, axis (0,*,0) +Y). Independent truths:
// * every interface found is checked by quadrature: points on one side's triangles whose
//   nearest point on the other side is within the contact tolerance, reached along that
//   facet's normal (not sideways past its edge), and whose facet there faces the opposite way;
// * PROVENANCE.txt lists the coincident-face contacts found at 5e-4 × diagonal: 1-10, 6-7, 6-8,
//   7-8, 8-9, 9-14, 10-11, 11-12, 13-14, 13-15, 13-16, 14-15 (1-based part numbers), and "columns
//   2-5 show no coincident faces with plates";
// * the STEP source (source_presse_asm.step, planes, cylinders, cones and tori only: no thread is
//   modelled) has the screw presse_13 as a cylinder of radius 12 (M24 nominal) through the nut
//   presse_15, whose bore is a cylinder of radius 9.646875 over the nut's whole height 32.6:
//   the CAD overlaps by 2.35 radially (about 5e3 mm³, measured by Monte Carlo with numpy on the
//   meshes). The columns 02-05 (r 15) end at y = 460 under through holes of r 15 in plate 06:
//   their faces meet along the circle only.
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <set>

#include "support/test_support.h"
#include "symhex/classify/classify_assembly.h"
#include "symhex/core/error.h"
#include "symhex/interfaces/find_interfaces.h"
#include "symhex/io/read_assembly.h"
#include "symhex/meridian/make_meridian_inputs.h"

using namespace symhex;

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

// Area of a's surface lying on b's (within tol, opposite normals within 20°): a 7-point rule
// per triangle, refined to m × m sub-triangle centroids (m ~ longest edge / tol, at most 48)
// on triangles with a point within 5 tol of b, so thin contact rings are resolved.
double contact_area_by_quadrature(const TriangleMesh& a, const TriangleMesh& b, double tol) {
  Mesh mb;
  std::vector<Mesh::Vertex_index> v;
  for (const Vec3& p : b.vertices) v.push_back(mb.add_vertex(K::Point_3(p.x, p.y, p.z)));
  for (const auto& t : b.triangles) mb.add_face(v[t[0]], v[t[1]], v[t[2]]);
  Tree tree(faces(mb).first, faces(mb).second, mb);
  tree.accelerate_distance_queries();
  const double cos_limit = std::cos(20.0 * M_PI / 180);
  // 0: no, 1: contact, 2: near (within 5 tol) but no contact.
  auto probe = [&](const Vec3& q, const Vec3& n) {
    const auto [closest, face] = tree.closest_point_and_primitive(K::Point_3(q.x, q.y, q.z));
    const double d = std::sqrt(CGAL::squared_distance(closest, K::Point_3(q.x, q.y, q.z)));
    if (d > 5 * tol) return 0;
    if (d > tol) return 2;
    const auto h = mb.halfedge(face);
    const auto& A = mb.point(mb.source(h));
    const auto& B = mb.point(mb.target(h));
    const auto& C = mb.point(mb.target(mb.next(h)));
    const K::Vector_3 nb = CGAL::cross_product(B - A, C - A);
    const double len = std::sqrt(nb.squared_length());
    if (len == 0) return 2;
    // A point beside the other face (its nearest point on an edge, reached sideways) is not on it.
    if (d > 0.01 * tol) {
      const K::Vector_3 off = K::Point_3(q.x, q.y, q.z) - closest;
      if (std::fabs(off * nb) / (len * d) < cos_limit) return 2;
    }
    return -(n.x * nb.x() + n.y * nb.y() + n.z * nb.z()) / len >= cos_limit ? 1 : 2;
  };
  const double bary[7][3] = {{1. / 3, 1. / 3, 1. / 3}, {0.6, 0.2, 0.2}, {0.2, 0.6, 0.2}, {0.2, 0.2, 0.6},
                             {0.05, 0.475, 0.475}, {0.475, 0.05, 0.475}, {0.475, 0.475, 0.05}};
  double area = 0;
  for (std::size_t t = 0; t < a.triangles.size(); ++t) {
    const Vec3 p0 = a.vertices[a.triangles[t][0]], p1 = a.vertices[a.triangles[t][1]], p2 = a.vertices[a.triangles[t][2]];
    const Vec3 nr = cross(p1 - p0, p2 - p0);
    const double ta = 0.5 * norm(nr);
    if (ta == 0) continue;
    const Vec3 n = nr / (2 * ta);
    int hits = 0;
    bool near = false;
    for (const auto& w : bary) {
      const int r = probe(p0 * w[0] + p1 * w[1] + p2 * w[2], n);
      hits += r == 1;
      near = near || r != 0;
    }
    if (!near) continue;
    const double longest = std::max({distance(p0, p1), distance(p1, p2), distance(p2, p0)});
    const int m = std::clamp(static_cast<int>(std::ceil(longest / tol)), 3, 48);
    if (hits == 7 && m <= 3) { area += ta; continue; }
    int fine = 0, total = 0;
    for (int i = 0; i < m; ++i)
      for (int j = 0; i + j < m; ++j) {
        // Upward sub-triangle (i, j) and, when it exists, the downward one.
        for (int down = 0; down < 2; ++down) {
          if (down && i + j + 1 >= m) continue;
          const double u = down ? (i + 2.0 / 3) / m : (i + 1.0 / 3) / m;
          const double w = down ? (j + 2.0 / 3) / m : (j + 1.0 / 3) / m;
          ++total;
          fine += probe(p0 * (1 - u - w) + p1 * u + p2 * w, n) == 1;
        }
      }
    area += ta * fine / total;
  }
  return area;
}

struct PresseRun {
  Assembly assembly;
  ClassifyResult cls;
  MeridianArrangement arrangement;
};

// presse_assembly.obj, without the components named in `leave_out`.
PresseRun read_presse(const std::set<std::string>& leave_out) {
  PresseRun r;
  const Assembly all = read_assembly({test::shared_data("presse_asm/presse_assembly.obj").string()});
  REQUIRE(all.components.size() == 16);
  for (const auto& c : all.components)
    if (!leave_out.count(c.name)) r.assembly.components.push_back(c);
  r.cls = classify_assembly(r.assembly, Axis{{0, 0, 0}, {0, 1, 0}});
  r.arrangement = build_meridian_arrangement(r.assembly, r.cls.axis, make_meridian_inputs(r.cls));
  return r;
}

}  // namespace

TEST_CASE("presse_asm: the screw presse_13 through the nut presse_15 is an interpenetration naming both",
          "[interfaces][slow]") {
  const PresseRun p = read_presse({});
  try {
    find_interfaces(p.assembly, p.cls, p.arrangement);
    FAIL("no error");
  } catch (const GeometryError& e) {
    const std::string what = e.what();
    INFO(what);
    CHECK(what.find("components 'presse_13' and 'presse_15' interpenetrate") != std::string::npos);
    // The radial overlap is 12 − 9.646875 = 2.35; a vertex of the screw lies up to
    // 12 − 9.646875 cos(π/12) = 2.68 from the nut's 12-facet bore (the depth is measured to
    // the nut's surface).
    const auto at = what.find(" lies ");
    REQUIRE(at != std::string::npos);
    const double depth = std::stod(what.substr(at + 6));
    CHECK(depth >= 2.3);
    CHECK(depth <= 2.8);
  }
}

TEST_CASE("presse_asm without the nut: every 3D interface agrees with an independent quadrature", "[interfaces][slow]") {
  const PresseRun p = read_presse({"presse_15"});
  const Assembly& a = p.assembly;
  const InterfaceResult res = find_interfaces(a, p.cls, p.arrangement);
  const double tol = res.contact_tolerance_abs;
  std::map<std::pair<std::string, std::string>, double> area_by_pair;
  std::map<std::pair<std::string, std::string>, int> three_d;
  std::map<std::pair<std::string, std::string>, std::pair<int, int>> index;
  for (const auto& i : res.interfaces) {
    const std::pair<std::string, std::string> key{a.components[i.components[0]].name, a.components[i.components[1]].name};
    area_by_pair[key] += i.area;
    index[key] = {i.components[0], i.components[1]};
    if (i.method != "meridian") ++three_d[key];
  }
  for (const auto& n : res.notes) WARN(n);
  // 01-10, 06-07, 10-11, 11-12 are genuinely 3D (non-axisymmetric zones).
  CHECK(three_d.size() >= 4);
  for (const auto& [pair, area] : area_by_pair) {
    const auto [i, j] = index[pair];
    const double q = contact_area_by_quadrature(a.components[i].mesh, a.components[j].mesh, tol);
    INFO(pair.first << " - " << pair.second << ": found " << area << ", quadrature " << q << ", 3D interfaces "
                    << three_d[pair]);
    if (three_d[pair] == 0) {
      WARN("meridian only (not this stage's): " << pair.first << " - " << pair.second << " found " << area
                                                << ", quadrature " << q);
      continue;
    }
    // Tolerant contacts of differently tessellated faces: within 5 % of the quadrature.
    CHECK(area == Approx(q).epsilon(0.05));
  }
  // The columns meet the plates along circles only: no interface, and what the quadrature
  // sees there is the slivers between the two faceted circles (under 2 % of the end disc).
  for (const char* column : {"presse_02", "presse_03", "presse_04", "presse_05"})
    for (const char* plate : {"presse_01", "presse_06"}) {
      INFO(column << " - " << plate);
      const std::pair<std::string, std::string> key = std::string(plate) < column ? std::make_pair(std::string(plate), std::string(column))
                                                                                  : std::make_pair(std::string(column), std::string(plate));
      CHECK(area_by_pair.count(key) == 0);
    }
  for (std::size_t c = 0; c < a.components.size(); ++c) {
    if (a.components[c].name != "presse_02") continue;
    for (std::size_t d = 0; d < a.components.size(); ++d)
      if (a.components[d].name == "presse_06")
        CHECK(contact_area_by_quadrature(a.components[c].mesh, a.components[d].mesh, tol) < 0.02 * M_PI * 15 * 15);
  }
  // The provenance's coincident-face contacts (1-based) without the nut's (13-15, 14-15).
  const std::set<std::pair<int, int>> listed = {{1, 10}, {6, 7}, {6, 8}, {7, 8}, {8, 9}, {9, 14},
                                                {10, 11}, {11, 12}, {13, 14}, {13, 16}};
  for (const auto& [u, v] : listed) {
    char na[32], nb[32];
    std::snprintf(na, sizeof na, "presse_%02d", u);
    std::snprintf(nb, sizeof nb, "presse_%02d", v);
    INFO(na << " - " << nb);
    CHECK(area_by_pair.count({na, nb}) == 1);
  }
}
