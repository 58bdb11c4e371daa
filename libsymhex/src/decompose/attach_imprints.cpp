// Imprints tracked through decomposition (issue 7 item 3): each interface's boundary curves
// attached to the EMR cells of both sides whose (r, z) regions hold them; for sector cells the
// curves are rotated by a multiple of the interface's period into the column's master sector.
#include "symhex/decompose/attach_imprints.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "decompose/decompose_detail.h"
#include "meridian/profile_chains.h"
#include "symhex/core/angles.h"
#include "symhex/core/axis.h"

namespace symhex {
namespace {

// A cell's regions as closed (r, z) polygons (outer loops and holes).
struct RegionShape {
  std::vector<std::vector<Vec2>> loops;
  BBox box;
};

RegionShape region_shape(const CellGraph& g, const CellRegion& region) {
  RegionShape s;
  for (const auto& loop : region.loops) {
    // A loop naming an edge the graph does not have is no polygon: skipped.
    bool valid = true;
    for (const EdgeUse& u : loop) valid = valid && u.edge >= 0 && u.edge < static_cast<std::int32_t>(g.edges.size());
    if (!valid) continue;
    std::vector<Vec2> pts = detail::loop_points(g, loop);
    for (const Vec2& p : pts) s.box.extend(Vec3{p.x, p.y, 0});
    if (pts.size() >= 3) s.loops.push_back(std::move(pts));
  }
  return s;
}

// Distance of p to the region's boundary and whether p lies inside (even-odd over all loops).
void locate(const RegionShape& s, Vec2 p, double& boundary, bool& inside) {
  boundary = std::numeric_limits<double>::infinity();
  inside = false;
  for (const auto& loop : s.loops)
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Vec2 a = loop[i], b = loop[(i + 1) % loop.size()];
      boundary = std::min(boundary, detail::point_segment_distance(p, a, b));
      if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (b.x - a.x) * (p.y - a.y) / (b.y - a.y)) inside = !inside;
    }
}

std::string name_of(const std::vector<std::string>& names, std::int32_t c) {
  return c >= 0 && c < static_cast<std::int32_t>(names.size()) ? names[c] : "#" + std::to_string(c);
}

}  // namespace

std::vector<std::string> attach_imprints(Emr& emr, const InterfaceResult& interfaces,
                                         const std::vector<std::string>& component_names,
                                         const AttachImprintsOptions& options) {
  std::vector<std::string> warnings;
  emr.imprints.clear();
  const double tol = options.tolerance_abs > 0 ? options.tolerance_abs : interfaces.contact_tolerance_abs;
  const CylindricalFrame frame(emr.axis);
  // Region shapes once, by region index.
  std::vector<RegionShape> shapes(emr.graph.regions.size());
  for (std::size_t r = 0; r < shapes.size(); ++r) shapes[r] = region_shape(emr.graph, emr.graph.regions[r]);
  // A component without cells of its own is a congruent member: its imprints go to the
  // master's cells, rotated back by the member's rotation.
  auto master_of = [&](std::int32_t c, double& rotation) {
    rotation = 0;
    for (const auto& g : emr.congruent)
      for (std::size_t k = 0; k < g.members.size(); ++k)
        if (g.members[k] == c && g.master != c) {
          rotation = k < g.rotations_rad.size() ? -g.rotations_rad[k] : 0.0;
          return g.master;
        }
    return c;
  };
  auto warn = [&](const std::string& w) {
    warnings.push_back(w);
    emr.warnings.push_back(w);
  };
  for (std::size_t i = 0; i < interfaces.interfaces.size(); ++i) {
    const Interface3D& in = interfaces.interfaces[i];
    const bool meridian = in.method == "meridian";
    if (meridian && !options.include_meridian) continue;
    if (in.imprints.empty()) continue;
    char label[512];
    std::snprintf(label, sizeof label, "interface %zu of '%s' and '%s' (%s, order %d)", i,
                  name_of(component_names, in.components[0]).c_str(), name_of(component_names, in.components[1]).c_str(),
                  in.cls.c_str(), in.order);
    const double period = 2 * M_PI / std::max(in.order, 1);
    for (int side = 0; side < 2; ++side) {
      double member_rotation = 0;
      const std::int32_t comp = master_of(in.components[side], member_rotation);
      bool attached = false;
      for (const EmrCell& cell : emr.cells) {
        if (cell.component != comp) continue;
        CellImprint ci;
        ci.interface = static_cast<std::int32_t>(i);
        ci.cell = cell.id;
        ci.component = comp;
        ci.other_component = in.components[1 - side];
        ci.order = in.order;
        ci.cls = in.cls;
        const Column* column = cell.kind == CellKind::kSector && cell.column >= 0 &&
                                       cell.column < static_cast<std::int32_t>(emr.columns.size())
                                   ? &emr.columns[cell.column]
                                   : nullptr;
        double theta_lo = std::numeric_limits<double>::infinity(), theta_hi = -theta_lo;
        for (const ImprintCurve& curve : in.imprints) {
          // Which points the cell's regions hold, and how far they are from the regions' boundary.
          bool held = false;
          double off = 0;
          for (const Vec2& p : curve.rz) {
            double best_boundary = std::numeric_limits<double>::infinity();
            bool in_region = false;
            for (std::int32_t r : cell.regions) {
              if (r < 0 || r >= static_cast<std::int32_t>(shapes.size())) continue;
              const RegionShape& s = shapes[r];
              if (p.x < s.box.min.x - tol || p.x > s.box.max.x + tol || p.y < s.box.min.y - tol || p.y > s.box.max.y + tol)
                continue;
              double b;
              bool inside;
              locate(s, p, b, inside);
              best_boundary = std::min(best_boundary, b);
              in_region = in_region || inside;
            }
            if (!in_region && !(best_boundary <= tol)) continue;
            held = true;
            off = std::max(off, best_boundary);
          }
          if (!held) continue;
          // The 3D points: meridian chains sit at θ = 0 (any θ is theirs); 3D curves are in
          // the interface's master sector, rotated here into the column's.
          std::vector<Vec3> pts;
          pts.reserve(curve.points.size());
          for (const Vec3& p : curve.points) pts.push_back(member_rotation != 0 ? frame.rotate(p, member_rotation) : p);
          // Output pieces: the whole curve rotated by one multiple of the interface's period,
          // or (a curve that fits no single rotation: cut by the column's θ0) the curve split
          // where it crosses the column's sector cuts, each piece rotated into the sector.
          struct Piece {
            std::vector<Vec3> pts;
            bool closed = false;
            double rotation = 0;
          };
          std::vector<Piece> out_pieces;
          bool fits = true;
          if (column && column->order > 1 && !pts.empty()) {
            const double sector = 2 * M_PI / column->order;
            // The curve's θ-range, unwrapped about its first point.
            const double t_first = frame.to_cylindrical(pts[0]).theta;
            double lo = 0, hi = 0, slack = 0;
            for (const Vec3& p : pts) {
              const Cylindrical c = frame.to_cylindrical(p);
              const double d = wrap_angle_pi(c.theta - t_first);
              lo = std::min(lo, d);
              hi = std::max(hi, d);
              if (c.r > tol) slack = std::max(slack, tol / c.r);
            }
            double rotation = 0;
            if (meridian) {
              rotation = column->theta0_rad + 0.5 * sector - t_first;  // mid-sector
            } else {
              fits = false;
              const int copies = std::max(in.order, 1);
              for (int k = 0; k < copies && !fits; ++k) {
                double start = std::fmod(t_first + lo + k * period - column->theta0_rad, 2 * M_PI);
                if (start < 0) start += 2 * M_PI;
                for (const double s0 : {start, start - 2 * M_PI}) {
                  if (s0 >= -slack && s0 + (hi - lo) <= sector + slack) {
                    fits = true;
                    rotation = column->theta0_rad + s0 - (t_first + lo);
                    break;
                  }
                }
              }
            }
            if (fits) {
              out_pieces.push_back({pts, curve.closed, rotation});
            } else {
              // Split at the cuts θ0 + mS (S = 2π/n of the column); piece m is rotated by −mS,
              // which is a symmetry of the interface when its order is a multiple of n.
              fits = in.order % column->order == 0;
              std::vector<Vec3> walk = pts;
              if (curve.closed) walk.push_back(pts[0]);
              std::vector<double> u(walk.size());
              {
                double u0 = std::fmod(frame.to_cylindrical(walk[0]).theta - column->theta0_rad, 2 * M_PI);
                if (u0 < 0) u0 += 2 * M_PI;
                u[0] = u0;
                for (std::size_t q = 1; q < walk.size(); ++q)
                  u[q] = u[q - 1] + wrap_angle_pi(frame.to_cylindrical(walk[q]).theta - frame.to_cylindrical(walk[q - 1]).theta);
              }
              auto cell_of = [&](double x) { return static_cast<long>(std::floor(x / sector)); };
              const Vec3 o = emr.axis.point;
              std::vector<std::pair<long, std::vector<Vec3>>> runs;
              runs.push_back({cell_of(u[0]), {walk[0]}});
              for (std::size_t q = 1; q < walk.size(); ++q) {
                long m0 = cell_of(u[q - 1]);
                const long m1 = cell_of(u[q]);
                while (m0 != m1) {
                  // The cut between sector m0 and the next one towards m1.
                  const long cut = m1 > m0 ? m0 + 1 : m0;
                  const double th = column->theta0_rad + cut * sector;
                  const Vec3 n = frame.e_y() * std::cos(th) - frame.e_x() * std::sin(th);
                  const double s0 = dot(walk[q - 1] - o, n), s1 = dot(walk[q] - o, n);
                  const double t = s0 != s1 ? std::clamp(s0 / (s0 - s1), 0.0, 1.0) : 0.5;
                  const Vec3 x = walk[q - 1] + (walk[q] - walk[q - 1]) * t;
                  runs.back().second.push_back(x);
                  m0 = m1 > m0 ? m0 + 1 : m0 - 1;
                  runs.push_back({m0, {x}});
                }
                runs.back().second.push_back(walk[q]);
              }
              // A closed curve: its last run continues into its first.
              if (curve.closed && runs.size() > 1 && runs.back().first == runs.front().first) {
                auto& last = runs.back().second;
                last.insert(last.end(), runs.front().second.begin() + 1, runs.front().second.end());
                runs.front() = std::move(runs.back());
                runs.pop_back();
              }
              for (auto& [m, run] : runs)
                if (run.size() >= 2) out_pieces.push_back({std::move(run), false, -static_cast<double>(m) * sector});
            }
          } else {
            out_pieces.push_back({pts, curve.closed, 0.0});
          }
          for (Piece& piece : out_pieces) {
            if (piece.rotation != 0)
              for (Vec3& p : piece.pts) p = frame.rotate(p, piece.rotation);
            std::vector<Vec2> rz;
            rz.reserve(piece.pts.size());
            for (const Vec3& p : piece.pts) {
              const Cylindrical c = frame.to_cylindrical(p);
              rz.push_back({c.r, c.z});
              if (c.r <= tol) continue;
              double t = c.theta;
              if (column) {
                t = std::fmod(t - column->theta0_rad, 2 * M_PI);
                if (t < 0) t += 2 * M_PI;
                // A point on the θ0 cut seen from below belongs to the sector's start.
                if (column->order > 1 && t > 2 * M_PI - tol / c.r) t -= 2 * M_PI;
                t += column->theta0_rad;
              }
              theta_lo = std::min(theta_lo, t);
              theta_hi = std::max(theta_hi, t);
            }
            ci.points.push_back(std::move(piece.pts));
            ci.rz.push_back(out_pieces.size() == 1 ? curve.rz : rz);
            ci.closed.push_back(piece.closed);
            ci.rotations_rad.push_back(piece.rotation + member_rotation);
          }
          ci.on_sector_cut = ci.on_sector_cut || curve.on_sector_cut;
          ci.in_sector = ci.in_sector && fits;
          ci.max_boundary_distance_abs = std::max(ci.max_boundary_distance_abs, off);
        }
        if (ci.points.empty()) continue;
        ci.theta_lo_rad = theta_lo <= theta_hi ? theta_lo : 0;
        ci.theta_hi_rad = theta_lo <= theta_hi ? theta_hi : 0;
        if (column) {
          ci.column = column->id;
          if (!ci.in_sector) {
            char w[768];
            std::snprintf(w, sizeof w,
                          "%s: its imprint on '%s' does not fit in column %d's master sector [%.6g, %.6g] rad (the "
                          "interface's theta0 %.6g %s a gap)",
                          label, name_of(component_names, comp).c_str(), column->id, column->theta0_rad,
                          column->theta0_rad + 2 * M_PI / column->order, in.theta0_rad,
                          in.theta0_in_gap ? "in" : "not in");
            warn(w);
          }
        }
        if (!meridian && ci.max_boundary_distance_abs > tol) {
          char w[768];
          std::snprintf(w, sizeof w,
                        "%s: its imprint lies up to %.6g inside cell %d of '%s', beyond the tolerance %.6g (the "
                        "contact's extent is no cell boundary there)",
                        label, ci.max_boundary_distance_abs, cell.id, name_of(component_names, comp).c_str(), tol);
          warn(w);
        }
        emr.imprints.push_back(std::move(ci));
        attached = true;
      }
      if (!attached)
        warn(std::string(label) + ": no cell of '" + name_of(component_names, in.components[side]) +
             "' holds its imprint");
    }
  }
  return warnings;
}

}  // namespace symhex
