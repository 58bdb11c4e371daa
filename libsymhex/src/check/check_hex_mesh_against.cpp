// The only TU of the check that includes CGAL: AABB trees over the input triangles.
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <vector>

#include "check/hex_mesh_faces.h"
#include "symhex/check/check_hex_mesh.h"
#include "symhex/core/error.h"
#include "symhex/core/tolerance.h"

namespace symhex {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangle = K::Triangle_3;
using Point = K::Point_3;
using Primitive = CGAL::AABB_triangle_primitive<K, std::vector<Triangle>::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

Point to_point(const Vec3& v) { return Point(v.x, v.y, v.z); }

/// The surface of one component (or of all): its triangles and their tree.
struct Surface {
  std::vector<Triangle> triangles;
  std::unique_ptr<Tree> tree;
  BBox box;

  void add(const TriangleMesh& mesh) {
    for (const auto& t : mesh.triangles) {
      const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
      Triangle tri(to_point(a), to_point(b), to_point(c));
      if (tri.is_degenerate()) continue;  // a zero-area facet adds nothing to a distance
      triangles.push_back(tri);
      box.extend(a);
      box.extend(b);
      box.extend(c);
    }
  }
  void build() {
    if (triangles.empty()) return;
    tree = std::make_unique<Tree>(triangles.begin(), triangles.end());
    tree->accelerate_distance_queries();
  }
  double distance(const Vec3& p) const {
    if (!tree) return std::numeric_limits<double>::infinity();
    return std::sqrt(CGAL::to_double(tree->squared_distance(to_point(p))));
  }
  /// Lower bound of the distance from p to the surface (its bounding box).
  double box_distance(const Vec3& p) const {
    if (box.empty()) return std::numeric_limits<double>::infinity();
    double d2 = 0;
    for (int a = 0; a < 3; ++a) {
      const double lo = box.min[a] - p[a], hi = p[a] - box.max[a];
      const double e = std::max({lo, hi, 0.0});
      d2 += e * e;
    }
    return std::sqrt(d2);
  }
};

}  // namespace

CheckAgainstResult check_hex_mesh_against(const HexMesh& mesh, const Assembly& assembly, const CheckOptions& options) {
  CheckAgainstResult out;
  out.check = check_hex_mesh(mesh, options);
  AgainstResult& a = out.against;
  if (assembly.triangle_count() == 0) throw InputError("check --against: the input assembly has no triangles");

  const std::size_t nc = assembly.components.size();
  std::vector<Surface> surfaces(nc);
  Surface all;
  for (std::size_t c = 0; c < nc; ++c) {
    surfaces[c].add(assembly.components[c].mesh);
    surfaces[c].build();
    all.add(assembly.components[c].mesh);
  }
  all.build();
  a.assembly_diagonal = assembly.bbox().diagonal();

  // Which input component each mesh component id is.
  std::vector<int> component_of_id;  // mesh component id -> assembly index, -1 unknown
  const std::size_t mesh_components = std::max(mesh.component_names.size(), out.check.component_volumes.size());
  a.component_mapping = "none";
  if (!mesh.component_ids.empty() && mesh_components > 0) {
    std::map<std::string, int> by_name;
    for (std::size_t c = 0; c < nc; ++c) by_name.emplace(assembly.components[c].name, static_cast<int>(c));
    bool all_named = mesh.component_names.size() >= mesh_components;
    for (std::size_t k = 0; all_named && k < mesh_components; ++k) all_named = by_name.count(mesh.component_names[k]) > 0;
    if (all_named) {
      a.component_mapping = "name";
      for (std::size_t k = 0; k < mesh_components; ++k) component_of_id.push_back(by_name[mesh.component_names[k]]);
    } else if (mesh_components == nc) {
      a.component_mapping = "index";
      for (std::size_t k = 0; k < nc; ++k) component_of_id.push_back(static_cast<int>(k));
    }
  }
  auto owner = [&](std::uint32_t hex) {
    if (component_of_id.empty()) return -1;
    const std::int32_t id = mesh.component_ids[hex];
    return id >= 0 && static_cast<std::size_t>(id) < component_of_id.size() ? component_of_id[id] : -1;
  };

  // Volumes per component.
  for (std::size_t c = 0; c < nc; ++c) {
    ComponentCheck cc;
    cc.name = assembly.components[c].name;
    cc.input_volume = assembly.components[c].mesh.volume();
    a.input_volume += cc.input_volume;
    for (std::size_t k = 0; k < component_of_id.size(); ++k)
      if (component_of_id[k] == static_cast<int>(c)) {
        cc.mapped = true;
        if (k < out.check.component_volumes.size()) cc.mesh_volume += out.check.component_volumes[k];
      }
    a.components.push_back(cc);
  }
  if (a.input_volume != 0) a.volume_deviation_rel = (out.check.volume - a.input_volume) / a.input_volume;

  // Boundary quads on an interface, and boundary-node distances.
  detail::HexMeshFaces faces = detail::collect_hex_mesh_faces(mesh, 0);
  const double noise_abs = make_tolerance(assembly.bbox()).floor_abs();
  const double floor_abs = std::max(options.interface_rel * a.assembly_diagonal, noise_abs);
  std::vector<char> boundary_node(mesh.nodes.size(), 0);
  for (const auto& f : faces.boundary) {
    const Hex& hex = mesh.hexes[f.hex];
    const auto& lf = kHexFaces[f.face];
    Vec3 centre{0, 0, 0};
    for (int k = 0; k < 4; ++k) {
      centre += mesh.nodes[hex[lf[k]]];
      boundary_node[hex[lf[k]]] = 1;
    }
    centre *= 0.25;
    // A free quad beside a flush contact has its centre half an element from the other surface:
    // keep the floor below a quarter of its shortest edge so thin layers are not flagged.
    double shortest = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 4; ++k) shortest = std::min(shortest, distance(mesh.nodes[hex[lf[k]]], mesh.nodes[hex[lf[(k + 1) % 4]]]));
    const double quad_floor = std::max(noise_abs, std::min(floor_abs, 0.25 * shortest));
    const int own = owner(f.hex);
    bool on_interface = false;
    if (own >= 0) {
      // On the surface of a component other than its own (within the local chord error).
      const double d_own = surfaces[own].distance(centre);
      const double tol = std::max(quad_floor, options.interface_chord_factor * (std::isfinite(d_own) ? d_own : 0.0));
      for (std::size_t c = 0; c < nc && !on_interface; ++c) {
        if (static_cast<int>(c) == own || surfaces[c].box_distance(centre) > tol) continue;
        on_interface = surfaces[c].distance(centre) <= tol;
      }
    } else {
      // Without ownership: on the surfaces of two different components.
      double d1 = std::numeric_limits<double>::infinity(), d2 = d1;
      for (std::size_t c = 0; c < nc; ++c) {
        if (surfaces[c].box_distance(centre) > std::max(d2, quad_floor) && std::isfinite(d2)) continue;
        const double d = surfaces[c].distance(centre);
        if (d < d1) { d2 = d1; d1 = d; }
        else if (d < d2) d2 = d;
      }
      const double tol = std::max(quad_floor, options.interface_chord_factor * d1);
      on_interface = d2 <= tol;
    }
    if (on_interface) {
      ++a.interface_quads;
      if (a.interface_examples.size() < options.max_examples) a.interface_examples.push_back(f.hex);
    }
  }
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t v = 0; v < mesh.nodes.size(); ++v) {
    if (!boundary_node[v]) continue;
    const double d = all.distance(mesh.nodes[v]);
    sum += d;
    ++count;
    if (d > a.max_boundary_distance) {
      a.max_boundary_distance = d;
      a.worst_boundary_node = mesh.nodes[v];
    }
  }
  if (count) a.mean_boundary_distance = sum / static_cast<double>(count);
  if (a.assembly_diagonal > 0) a.max_boundary_distance_rel = a.max_boundary_distance / a.assembly_diagonal;
  return out;
}

}  // namespace symhex
