// Footprints (the (r, z) union of the images of a component's cyclic and non-axisymmetric
// triangles): the outline construction against the reference join of every image on the
// bundled examples (same regions, same emr.json), and on the fine occt_ball_socket mesh
// (where the join takes minutes) against an independent raster of the triangle images.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>

#include "meridian/compute_footprints.h"
#include "meridian/profile_chains.h"
#include "models/fixtures.h"
#include "support/test_support.h"
#include "symhex/classify/classify_assembly.h"
#include "symhex/decompose/decompose_assembly.h"
#include "symhex/io/read_assembly.h"
#include "symhex/io/write_emr.h"
#include "symhex/meridian/make_meridian_inputs.h"

using namespace symhex;

namespace {

struct Classified {
  Assembly assembly;
  ClassifyResult cls;
  std::vector<MeridianComponentInput> inputs;
};

Classified classify_file(const std::string& path) {
  Classified c;
  c.assembly = read_assembly({path});
  c.cls = classify_assembly(c.assembly, std::nullopt);
  c.inputs = make_meridian_inputs(c.cls);
  return c;
}

double distance_to_loops(const Vec2& p, const std::vector<std::vector<Vec2>>& loops) {
  double d = 1e300;
  for (const auto& L : loops)
    for (std::size_t i = 0; i < L.size(); ++i) d = std::min(d, detail::point_segment_distance(p, L[i], L[(i + 1) % L.size()]));
  return d;
}

/// Largest distance from a vertex of one footprint's loops to the other's (both ways).
double loop_deviation(const Footprint& a, const Footprint& b) {
  double worst = 0;
  for (const auto* pair : {&a, &b}) {
    const Footprint& other = pair == &a ? b : a;
    for (const auto& L : pair->loops)
      for (const Vec2& p : L) worst = std::max(worst, distance_to_loops(p, other.loops));
  }
  return worst;
}

bool inside_loops(const Vec2& p, const std::vector<std::vector<Vec2>>& loops) {
  bool in = false;
  for (const auto& L : loops)
    for (std::size_t i = 0; i < L.size(); ++i) {
      const Vec2 a = L[i], b = L[(i + 1) % L.size()];
      if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) in = !in;
    }
  return in;
}

bool in_triangle(const Vec2& p, const std::array<Vec2, 3>& T) {
  return cross(T[1] - T[0], p - T[0]) >= 0 && cross(T[2] - T[1], p - T[1]) >= 0 && cross(T[0] - T[2], p - T[2]) >= 0;
}

/// Two triangles overlap (more than touching) when no edge direction separates them.
bool images_overlap(const std::array<Vec2, 3>& a, const std::array<Vec2, 3>& b) {
  for (const auto* T : {&a, &b})
    for (int k = 0; k < 3; ++k) {
      const Vec2 e = (*T)[(k + 1) % 3] - (*T)[k];
      const Vec2 nrm{-e.y, e.x};
      double a0 = 1e300, a1 = -1e300, b0 = 1e300, b1 = -1e300;
      for (const Vec2& p : a) { a0 = std::min(a0, dot(nrm, p)); a1 = std::max(a1, dot(nrm, p)); }
      for (const Vec2& p : b) { b0 = std::min(b0, dot(nrm, p)); b1 = std::max(b1, dot(nrm, p)); }
      if (a1 <= b0 || b1 <= a0) return false;
    }
  return true;
}

void check_same_footprints(const Classified& c, const std::string& model) {
  const Tolerance tol(c.assembly.bbox(), MeridianOptions{}.tolerance);
  const CylindricalFrame frame(c.cls.axis);
  for (std::size_t k = 0; k < c.assembly.components.size(); ++k) {
    const auto& mesh = c.assembly.components[k].mesh;
    const auto id = static_cast<std::int32_t>(k);
    const auto outline = detail::compute_footprints(mesh, id, frame, c.inputs[k], tol);
    const auto join = detail::compute_footprints_by_join(mesh, id, frame, c.inputs[k], tol);
    INFO(model << " component " << c.assembly.components[k].name);
    REQUIRE(outline.size() == join.size());
    for (std::size_t f = 0; f < outline.size(); ++f) {
      // The same region in the same place of the list (emr.json depends on that order).
      CHECK(outline[f].area == Approx(join[f].area).epsilon(1e-9));
      CHECK(outline[f].faces == join[f].faces);
      CHECK(outline[f].order == join[f].order);
      CHECK(outline[f].loops.size() == join[f].loops.size());
      CHECK(loop_deviation(outline[f], join[f]) <= tol.contact_abs());
    }
  }
}

}  // namespace

TEST_CASE("footprints from the outline equal the join of every image on procedural flanges", "[meridian][footprint]") {
  for (const auto& fx : {models::make_flange(7, 97, 24), models::make_flange_with_dowel(10, 97, 24),
                         models::make_blind_holes(6, 96, 24, 4.0)}) {
    Classified c;
    c.assembly.components.push_back(Component{"flange", "", 0, fx.mesh});
    c.cls = classify_assembly(c.assembly, Axis{});
    c.inputs = make_meridian_inputs(c.cls);
    check_same_footprints(c, fx.symmetry);
  }
}

TEST_CASE("footprints from the outline equal the join of every image on the bundled examples", "[meridian][footprint]") {
  for (const char* name : {"flange.obj", "hub_casing.obj", "discs_c10_c4.obj", "engine5.obj"})
    check_same_footprints(classify_file(test::bundled_example(name).string()), name);
}

TEST_CASE("the outline and the join of every image give the same emr.json", "[meridian][footprint][slow]") {
  for (const char* name : {"flange.obj", "hub_casing.obj", "discs_c10_c4.obj", "engine5.obj"}) {
    INFO(name);
    const Classified c = classify_file(test::bundled_example(name).string());
    std::vector<std::string> names;
    for (const auto& comp : c.assembly.components) names.push_back(comp.name);
    std::string emr[2];
    for (int m = 0; m < 2; ++m) {
      MeridianOptions o;
      o.footprint_method = m == 0 ? FootprintMethod::kOutline : FootprintMethod::kJoin;
      const MeridianArrangement arr = build_meridian_arrangement(c.assembly, c.cls.axis, c.inputs, o);
      emr[m] = emr_json(decompose_assembly(c.assembly, c.cls, arr), names);
    }
    CHECK(emr[0] == emr[1]);
  }
}

TEST_CASE("occt_ball_socket footprints agree with a raster of the triangle images", "[meridian][footprint]") {
  // 89 678 triangles; the join of every image took > 14 min and 2.4 GB here.
  const Classified c = classify_file(test::shared_data("occt_ball_socket/Ball_assembly.obj").string());
  const Tolerance tol(c.assembly.bbox(), MeridianOptions{}.tolerance);
  const CylindricalFrame frame(c.cls.axis);
  std::size_t with_footprints = 0;
  for (std::size_t k = 0; k < c.assembly.components.size(); ++k) {
    const auto& mesh = c.assembly.components[k].mesh;
    const auto& in = c.inputs[k];
    INFO("component " << c.assembly.components[k].name);
    // Independent: the images straight from the mesh (non-degenerate ones, as unioned).
    std::vector<std::array<Vec2, 3>> tris;
    std::vector<std::size_t> tri_id;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      if (in.face_role[in.triangle_face[t]] != MeridianFaceRole::kFootprint) continue;
      std::array<Vec2, 3> T;
      for (int j = 0; j < 3; ++j) {
        const Cylindrical cy = frame.to_cylindrical(mesh.vertices[mesh.triangles[t][j]]);
        T[j] = {cy.r, cy.z};
      }
      const double a = 0.5 * cross(T[1] - T[0], T[2] - T[0]);
      if (std::abs(a) <= 16 * tol.floor_abs() * tol.floor_abs()) continue;
      if (a < 0) std::swap(T[1], T[2]);
      tris.push_back(T);
      tri_id.push_back(t);
    }
    const auto fps = detail::compute_footprints(mesh, static_cast<std::int32_t>(k), frame, in, tol);
    if (tris.empty()) {
      CHECK(fps.empty());
      continue;
    }
    ++with_footprints;
    // Extent: the union's extremes are the images' extremes, the input vertices' own.
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    for (const auto& T : tris)
      for (const Vec2& p : T) {
        lo[0] = std::min(lo[0], p.x); lo[1] = std::min(lo[1], p.y);
        hi[0] = std::max(hi[0], p.x); hi[1] = std::max(hi[1], p.y);
      }
    double flo[2] = {1e300, 1e300}, fhi[2] = {-1e300, -1e300};
    std::vector<std::vector<Vec2>> all_loops;
    double area = 0;
    for (const auto& f : fps) {
      area += f.area;
      for (const auto& L : f.loops) {
        all_loops.push_back(L);
        for (const Vec2& p : L) {
          flo[0] = std::min(flo[0], p.x); flo[1] = std::min(flo[1], p.y);
          fhi[0] = std::max(fhi[0], p.x); fhi[1] = std::max(fhi[1], p.y);
        }
      }
    }
    // Loops lose only vertices within 10 floor tolerances of their neighbours' segment.
    for (int d = 0; d < 2; ++d) {
      CHECK(std::abs(flo[d] - lo[d]) <= 10 * tol.floor_abs());
      CHECK(std::abs(fhi[d] - hi[d]) <= 10 * tol.floor_abs());
    }
    // Raster: a 200 x 200 grid over the extent; a point covered by an image is inside the
    // footprints and a point covered by none is outside, except within 10 floor
    // tolerances of a footprint loop.
    const int n = 200;
    const double dx = (hi[0] - lo[0]) / n, dy = (hi[1] - lo[1]) / n;
    std::vector<std::vector<std::size_t>> bucket(static_cast<std::size_t>(n) * n);
    auto cell = [&](double v, double l, double d) { return std::clamp(static_cast<int>(std::floor((v - l) / d)), 0, n - 1); };
    for (std::size_t i = 0; i < tris.size(); ++i) {
      const auto& T = tris[i];
      const int x0 = cell(std::min({T[0].x, T[1].x, T[2].x}), lo[0], dx), x1 = cell(std::max({T[0].x, T[1].x, T[2].x}), lo[0], dx);
      const int y0 = cell(std::min({T[0].y, T[1].y, T[2].y}), lo[1], dy), y1 = cell(std::max({T[0].y, T[1].y, T[2].y}), lo[1], dy);
      for (int x = x0; x <= x1; ++x)
        for (int y = y0; y <= y1; ++y) bucket[static_cast<std::size_t>(x) * n + y].push_back(i);
    }
    // Mesh-connected pieces of the images, merged where two images overlap: the independent
    // region count.
    std::vector<std::size_t> piece(tris.size());
    std::iota(piece.begin(), piece.end(), 0);
    std::function<std::size_t(std::size_t)> root = [&](std::size_t i) { return piece[i] == i ? i : piece[i] = root(piece[i]); };
    auto unite = [&](std::size_t a, std::size_t b) { piece[root(a)] = root(b); };
    {
      std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> edge_owner;
      for (std::size_t i = 0; i < tris.size(); ++i)
        for (int j = 0; j < 3; ++j) {
          std::uint32_t a = mesh.triangles[tri_id[i]][j], b = mesh.triangles[tri_id[i]][(j + 1) % 3];
          if (a > b) std::swap(a, b);
          auto [it, added] = edge_owner.emplace(std::make_pair(a, b), i);
          if (!added) unite(i, it->second);
        }
    }
    // Images that overlap (no separating axis) are in one region; touching at a point is not.
    for (std::size_t i = 0; i < tris.size(); ++i) {
      const auto& T = tris[i];
      const int x0 = cell(std::min({T[0].x, T[1].x, T[2].x}), lo[0], dx), x1 = cell(std::max({T[0].x, T[1].x, T[2].x}), lo[0], dx);
      const int y0 = cell(std::min({T[0].y, T[1].y, T[2].y}), lo[1], dy), y1 = cell(std::max({T[0].y, T[1].y, T[2].y}), lo[1], dy);
      for (int x = x0; x <= x1; ++x)
        for (int y = y0; y <= y1; ++y)
          for (std::size_t j : bucket[static_cast<std::size_t>(x) * n + y])
            if (root(i) != root(j) && images_overlap(T, tris[j])) unite(i, j);
    }
    int covered = 0, mismatched_far = 0;
    for (int x = 0; x < n; ++x)
      for (int y = 0; y < n; ++y) {
        const Vec2 p{lo[0] + (x + 0.5) * dx, lo[1] + (y + 0.5) * dy};
        bool by_images = false;
        for (std::size_t i : bucket[static_cast<std::size_t>(x) * n + y]) by_images = by_images || in_triangle(p, tris[i]);
        covered += by_images;
        if (by_images != inside_loops(p, all_loops) && distance_to_loops(p, all_loops) > 10 * tol.floor_abs()) ++mismatched_far;
      }
    CHECK(mismatched_far == 0);
    // Area: the raster's, within one cell row along the outline.
    double perimeter = 0;
    for (const auto& L : all_loops)
      for (std::size_t i = 0; i < L.size(); ++i) perimeter += norm(L[(i + 1) % L.size()] - L[i]);
    CHECK(std::abs(covered * dx * dy - area) <= perimeter * std::max(dx, dy));
    std::size_t pieces = 0;
    for (std::size_t i = 0; i < tris.size(); ++i) pieces += root(i) == i;
    CHECK(fps.size() == pieces);
  }
  CHECK(with_footprints >= 1);
}
