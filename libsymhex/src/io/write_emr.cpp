#include "symhex/io/write_emr.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <set>
#include <sstream>

#include "decompose/decompose_detail.h"
#include "io/svg_frame.h"
#include "symhex/core/error.h"

namespace symhex {

namespace {

using Json = nlohmann::ordered_json;

const char* role_name(CellEdgeRole r) {
  switch (r) {
    case CellEdgeRole::kBoundary: return "boundary";
    case CellEdgeRole::kInterface: return "interface";
    case CellEdgeRole::kAxis: return "axis";
    case CellEdgeRole::kLinking: return "linking";
    case CellEdgeRole::kTransverse: return "transverse";
    case CellEdgeRole::kCoreRim: return "core-rim";
    case CellEdgeRole::kCut: return "cut";
  }
  return "?";
}

Json uses_json(const std::vector<EdgeUse>& uses) {
  Json a = Json::array();
  for (const auto& u : uses) a.push_back(u.reversed ? -(u.edge + 1) : u.edge);
  return a;
}

Json polygon_json(const std::vector<Vec2>& pts) {
  Json a = Json::array();
  for (const Vec2& p : pts) a.push_back({p.x, p.y});
  return a;
}

std::string hex_colour(CellKind k) {
  const auto c = cell_kind_colour(k);
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c[0], c[1], c[2]);
  return buf;
}

}  // namespace

std::array<unsigned char, 3> cell_kind_colour(CellKind kind) {
  switch (kind) {
    case CellKind::kRevolve: return {78, 121, 167};
    case CellKind::kSector: return {89, 161, 79};
    case CellKind::kCore: return {150, 150, 150};
    case CellKind::kTransition: return {242, 142, 43};
    case CellKind::kResidual: return {225, 87, 89};
  }
  return {0, 0, 0};
}

std::string emr_json(const Emr& emr, const std::vector<std::string>& names) {
  const CellGraph& g = emr.graph;
  Json j;
  j["schema"] = "symhex-emr/1";
  j["axis"] = {{"point", {emr.axis.point.x, emr.axis.point.y, emr.axis.point.z}},
               {"direction", {emr.axis.direction.x, emr.axis.direction.y, emr.axis.direction.z}}};
  j["intent"] = to_string(emr.intent);
  j["variant"] = emr.variant == EmrVariant::kAllSolid ? "all-solid" : "mixed-dimensional";
  j["size"] = emr.size_abs;
  j["core_radius"] = emr.core_radius_abs;
  j["components"] = names;
  Json graph;
  Json verts = Json::array();
  for (const Vec2& v : g.vertices) verts.push_back({v.x, v.y});
  graph["vertices"] = verts;
  Json edges = Json::array();
  for (const auto& e : g.edges) {
    Json ej;
    ej["vertices"] = {e.vertices[0], e.vertices[1]};
    ej["shape"] = polygon_json(e.shape);
    Json labels = Json::array();
    for (const auto& l : e.labels) labels.push_back({l[0], l[1]});
    ej["labels"] = labels;
    ej["role"] = role_name(e.role);
    edges.push_back(ej);
  }
  graph["edges"] = edges;
  Json regions = Json::array();
  for (const auto& r : g.regions) {
    Json rj;
    Json loops = Json::array(), polys = Json::array();
    for (const auto& L : r.loops) {
      loops.push_back(uses_json(L));
      polys.push_back(polygon_json(detail::loop_points(g, L)));
    }
    rj["loops"] = loops;
    rj["polygons"] = polys;
    rj["component"] = r.component;
    rj["cell"] = r.cell;
    rj["area"] = r.area;
    regions.push_back(rj);
  }
  graph["regions"] = regions;
  j["cell_graph"] = graph;

  Json cells = Json::array();
  for (const auto& c : emr.cells) {
    Json cj;
    cj["id"] = c.id;
    cj["kind"] = cell_kind_name(c.kind);
    cj["component"] = c.component;
    cj["regions"] = c.regions;
    cj["column"] = c.column;
    cj["transition"] = c.transition;
    cj["angular_group"] = c.angular_group;
    cj["order"] = c.order;
    cj["volume"] = c.volume;
    cj["revolved_volume"] = c.revolved_volume;
    if (!c.note.empty()) cj["note"] = c.note;
    cells.push_back(cj);
  }
  j["cells"] = cells;

  Json groups = Json::array();
  for (const auto& ag : emr.groups) {
    groups.push_back({{"id", ag.id}, {"cells", ag.cells}, {"orders", ag.orders}, {"lcm", ag.lcm},
                      {"multiplier", ag.multiplier}, {"divisions", ag.divisions}, {"phase", ag.phase_rad}});
  }
  j["angular_groups"] = groups;

  Json cols = Json::array(), transforms = Json::array();
  for (const auto& col : emr.columns) {
    Json cj;
    cj["id"] = col.id;
    cj["order"] = col.order;
    cj["sweep"] = to_string(col.sweep);
    cj["theta0"] = col.theta0_rad;
    cj["angular_group"] = col.angular_group;
    cj["footprints"] = col.footprints;
    cj["components"] = col.components;
    Json segs = Json::array();
    for (const auto& s : col.segments) {
      Json sj;
      sj["region"] = s.region;
      sj["component"] = s.component;
      sj["cell"] = s.cell;
      sj["level"] = s.level;
      sj["substrip"] = s.substrip;
      Json sides = Json::array();
      for (const auto& side : s.sides) sides.push_back(uses_json(side));
      sj["sides"] = sides;
      segs.push_back(sj);
    }
    cj["segments"] = segs;
    Json section = Json::array();
    for (const auto& l : col.section)
      section.push_back({{"component", l.component}, {"points", polygon_json(l.points)}, {"segments", l.segments}});
    cj["section"] = section;
    cj["strip"] = Json::array({col.strip_lo, col.strip_hi});
    cj["radial_strip"] = col.radial_strip;
    cj["substrip_lines"] = col.substrip_lines;
    cj["level_lines"] = col.level_lines;
    cj["reflected"] = col.reflected;
    cj["mirror_theta"] = col.mirror_theta_rad;
    // The master's angular range: half a sector [theta0, mirror_theta] when reflected.
    cj["master_theta"] = Json::array({col.theta0_rad, col.theta0_rad + (col.reflected ? M_PI : 2 * M_PI) / std::max(1, col.order)});
    cj["note"] = col.note;
    cols.push_back(cj);
    // Transforms: the master sector's rotations (and the reflection when the mirror test passed).
    Json rot = Json::array();
    for (int k = 1; k < col.order; ++k) rot.push_back(2 * M_PI * k / col.order);
    Json tj = {{"column", col.id}, {"rotations", rot}};
    // Reflected: the half sector is first reflected in the half-plane θ = theta (completing the
    // master sector), then the sector is rotated.
    if (col.reflected) tj["reflection"] = {{"theta", col.mirror_theta_rad}, {"master", Json::array({col.theta0_rad, col.mirror_theta_rad})}};
    transforms.push_back(tj);
  }
  j["columns"] = cols;
  for (const auto& c : emr.congruent)
    transforms.push_back({{"congruent_master", c.master}, {"members", c.members}, {"rotations", c.rotations_rad}});
  j["transforms"] = transforms;

  Json trans = Json::array();
  for (const auto& t : emr.transitions) {
    Json sides = Json::array();
    for (const auto& side : t.sides) sides.push_back(uses_json(side));
    trans.push_back({{"cell", t.cell}, {"region", t.region}, {"sides", sides}, {"fine_group", t.fine_group},
                     {"coarse_group", t.coarse_group}, {"fine_divisions", t.fine_divisions},
                     {"coarse_divisions", t.coarse_divisions}, {"steps", t.steps}, {"row_fractions", t.row_fractions}});
  }
  j["transitions"] = trans;

  // The interval constraint graph (the quad mesher's contract): hard equalities and ratios.
  Json cons = Json::array();
  for (const auto& col : emr.columns) {
    for (const auto& s : col.segments) {
      cons.push_back({{"type", "equal"}, {"what", "linking sides of a column segment"}, {"column", col.id},
                      {"a", uses_json(s.sides[1])}, {"b", uses_json(s.sides[3])}, {"equal_spacing", true}});
      cons.push_back({{"type", "equal"}, {"what", "transverse sides of a column segment"}, {"column", col.id},
                      {"a", uses_json(s.sides[0])}, {"b", uses_json(s.sides[2])}});
    }
    // Side-by-side segments: one layer count per level and one transverse count per sub-strip,
    // across void too (the column is swept as one (level, sub-strip) grid).
    if (!col.substrip_lines.empty()) {
      for (std::size_t a = 0; a < col.segments.size(); ++a)
        for (std::size_t b = a + 1; b < col.segments.size(); ++b) {
          const auto& sa = col.segments[a];
          const auto& sb = col.segments[b];
          if (sa.level == sb.level)
            cons.push_back({{"type", "equal"}, {"what", "linking sides of side-by-side segments of one level"},
                            {"column", col.id}, {"a", uses_json(sa.sides[1])}, {"b", uses_json(sb.sides[1])}});
          if (sa.substrip == sb.substrip)
            cons.push_back({{"type", "equal"}, {"what", "transverse sides of side-by-side segments of one sub-strip"},
                            {"column", col.id}, {"a", uses_json(sa.sides[0])}, {"b", uses_json(sb.sides[0])}});
        }
    }
    if (col.angular_group >= 0)
      cons.push_back({{"type", "divides"}, {"what", "sector arcs carry M_g / n"}, {"column", col.id},
                      {"group", col.angular_group}, {"order", col.order}});
  }
  for (const auto& ag : emr.groups)
    cons.push_back({{"type", "multiple"}, {"what", "M_g = k * lcm * multiplier"}, {"group", ag.id},
                    {"unit", std::lcm(ag.lcm, ag.multiplier)}, {"divisions", ag.divisions}});
  for (const auto& t : emr.transitions)
    cons.push_back({{"type", "ratio"}, {"what", "transition band"}, {"region", t.region},
                    {"fine", t.fine_divisions}, {"coarse", t.coarse_divisions}, {"steps", t.steps}});
  j["constraints"] = cons;

  // Both fine-intent variants: (a) profiles revolved; (b) every revolve cell cut into n sectors.
  Json variants = Json::array();
  {
    Json a = {{"name", "mixed-dimensional"}, {"revolve", "each revolve cell's regions revolved through its group's list"}};
    Json b = {{"name", "all-solid"}};
    Json sectors = Json::array();
    for (const auto& c : emr.cells) {
      if (c.kind != CellKind::kRevolve && c.kind != CellKind::kCore) continue;
      const auto& ag = emr.groups[c.angular_group];
      const int n = ag.orders.empty() ? 1 : ag.lcm;
      sectors.push_back({{"cell", c.id}, {"sectors", n}, {"divisions_per_sector", ag.divisions / std::max(1, n)}});
    }
    b["revolve_cells"] = sectors;
    variants.push_back(a);
    variants.push_back(b);
  }
  j["fine_variants"] = variants;

  const auto& vf = emr.volume_fractions;
  j["volume_fractions"] = {{"axisymmetric", vf.axisymmetric}, {"cyclic", vf.cyclic}, {"transition", vf.transition},
                           {"residual", vf.residual}};
  // Direct counts (estimates before meshing: boundary intervals of the size H).
  std::size_t direct_cells = 0;
  for (const auto& c : emr.cells)
    if (c.kind != CellKind::kResidual) ++direct_cells;
  j["direct"] = {{"cells", direct_cells},
                 {"profile_regions", g.regions.size()},
                 {"master_sectors", emr.columns.size()},
                 {"transition_bands", emr.transitions.size()}};
  Json congr = Json::array();
  for (const auto& c : emr.congruent)
    congr.push_back({{"master", c.master}, {"members", c.members}, {"rotations", c.rotations_rad}});
  j["congruent"] = congr;
  // Interface imprints attached to cells (attach_imprints; docs/emr.md "Imprints").
  Json imprints = Json::array();
  for (const CellImprint& ci : emr.imprints) {
    Json curves = Json::array();
    for (std::size_t k = 0; k < ci.points.size(); ++k) {
      Json pts = Json::array(), rz = Json::array();
      for (const Vec3& p : ci.points[k]) pts.push_back({p.x, p.y, p.z});
      if (k < ci.rz.size())
        for (const Vec2& p : ci.rz[k]) rz.push_back({p.x, p.y});
      curves.push_back({{"points", pts},
                        {"rz", rz},
                        {"closed", k < ci.closed.size() && ci.closed[k]},
                        {"rotation", k < ci.rotations_rad.size() ? ci.rotations_rad[k] : 0.0}});
    }
    imprints.push_back({{"interface", ci.interface},
                        {"cell", ci.cell},
                        {"component", ci.component},
                        {"other_component", ci.other_component},
                        {"column", ci.column},
                        {"order", ci.order},
                        {"class", ci.cls},
                        {"theta_range", {ci.theta_lo_rad, ci.theta_hi_rad}},
                        {"in_sector", ci.in_sector},
                        {"on_sector_cut", ci.on_sector_cut},
                        {"max_boundary_distance", ci.max_boundary_distance_abs},
                        {"curves", curves}});
  }
  j["imprints"] = imprints;
  j["warnings"] = emr.warnings;
  return j.dump(1);
}

std::vector<std::vector<std::int32_t>> assign_triangle_cells(const Assembly& assembly, const Emr& emr) {
  const CellGraph& g = emr.graph;
  const CylindricalFrame frame(emr.axis);
  std::vector<std::int32_t> master(assembly.components.size());
  std::iota(master.begin(), master.end(), 0);
  for (const auto& c : emr.congruent)
    for (auto m : c.members) master[m] = c.master;
  struct Shape { std::int32_t cell; std::vector<std::vector<Vec2>> loops; BBox box; };
  std::vector<std::vector<Shape>> shapes(assembly.components.size());
  for (const auto& r : g.regions) {
    if (r.component < 0 || r.cell < 0) continue;
    Shape s;
    s.cell = r.cell;
    for (const auto& L : r.loops) {
      s.loops.push_back(detail::loop_points(g, L));
      for (const Vec2& p : s.loops.back()) s.box.extend({p.x, p.y, 0});
    }
    shapes[r.component].push_back(std::move(s));
  }
  std::vector<std::vector<std::int32_t>> out(assembly.components.size());
  for (std::size_t c = 0; c < assembly.components.size(); ++c) {
    const auto& S = shapes[master[c]];
    const TriangleMesh& m = assembly.components[c].mesh;
    out[c].assign(m.triangles.size(), -1);
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      const auto& T = m.triangles[t];
      const Cylindrical cc = frame.to_cylindrical((m.vertices[T[0]] + m.vertices[T[1]] + m.vertices[T[2]]) / 3.0);
      const Vec2 p{cc.r, cc.z};
      std::int32_t cell = -1;
      for (const auto& s : S)
        if (p.x >= s.box.min.x && p.x <= s.box.max.x && p.y >= s.box.min.y && p.y <= s.box.max.y &&
            detail::point_in_loops(s.loops, p)) { cell = s.cell; break; }
      if (cell < 0) {
        double best = 1e300;
        for (const auto& s : S)
          for (const auto& L : s.loops)
            for (std::size_t i = 0; i < L.size(); ++i) {
              const Vec2 a = L[i], b = L[(i + 1) % L.size()], d = b - a;
              const double l2 = dot(d, d);
              const double u = l2 > 0 ? std::clamp(dot(p - a, d) / l2, 0.0, 1.0) : 0.0;
              const double dist = norm(p - (a + d * u));
              if (dist < best) { best = dist; cell = s.cell; }
            }
      }
      out[c][t] = cell;
    }
  }
  return out;
}

void write_cells_vtp(const std::string& path, const Assembly& assembly, const Emr& emr) {
  const auto cells = assign_triangle_cells(assembly, emr);
  std::size_t np = 0, nt = 0;
  for (const auto& c : assembly.components) { np += c.mesh.vertices.size(); nt += c.mesh.triangles.size(); }
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot open for writing");
  out.precision(17);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n<PolyData>\n<Piece NumberOfPoints=\""
      << np << "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"" << nt << "\">\n";
  out << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& c : assembly.components)
    for (const Vec3& v : c.mesh.vertices) out << v.x << " " << v.y << " " << v.z << "\n";
  out << "</DataArray>\n</Points>\n<Polys>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  std::size_t base = 0;
  for (const auto& c : assembly.components) {
    for (const auto& T : c.mesh.triangles) out << base + T[0] << " " << base + T[1] << " " << base + T[2] << "\n";
    base += c.mesh.vertices.size();
  }
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t t = 1; t <= nt; ++t) out << 3 * t << "\n";
  out << "</DataArray>\n</Polys>\n<CellData Scalars=\"kind\">\n";
  auto array = [&](const char* name, auto value) {
    out << "<DataArray type=\"Int32\" Name=\"" << name << "\" format=\"ascii\">\n";
    for (std::size_t c = 0; c < assembly.components.size(); ++c)
      for (std::size_t t = 0; t < cells[c].size(); ++t) out << value(c, cells[c][t]) << "\n";
    out << "</DataArray>\n";
  };
  array("cell", [](std::size_t, std::int32_t cell) { return cell; });
  array("kind", [&](std::size_t, std::int32_t cell) { return cell < 0 ? -1 : static_cast<int>(emr.cells[cell].kind); });
  array("component", [](std::size_t c, std::int32_t) { return static_cast<int>(c); });
  out << "<DataArray type=\"UInt8\" Name=\"colour\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (std::size_t c = 0; c < assembly.components.size(); ++c)
    for (std::size_t t = 0; t < cells[c].size(); ++t) {
      const auto col = cells[c][t] < 0 ? std::array<unsigned char, 3>{0, 0, 0} : cell_kind_colour(emr.cells[cells[c][t]].kind);
      out << int(col[0]) << " " << int(col[1]) << " " << int(col[2]) << "\n";
    }
  out << "</DataArray>\n</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  if (!out) throw InputError(path + ": write failed");
}

std::string profiles_svg(const Emr& emr, const std::vector<std::string>& names) {
  const CellGraph& g = emr.graph;
  BBox box;
  for (const Vec2& v : g.vertices) box.extend({v.x, v.y, 0});
  for (const auto& e : g.edges)
    for (const Vec2& v : e.shape) box.extend({v.x, v.y, 0});
  const detail::SvgFrame frame = detail::make_svg_frame(box, 220);
  const double w = frame.w, scale = frame.scale, pad = frame.pad;
  auto X = [&](double r) { return frame.x(r); };
  auto Y = [&](double z) { return frame.y(z); };
  std::ostringstream s;
  s.precision(6);
  detail::write_svg_open(s, frame);
  s << "<title>EMR cell graph (r right, z up)</title>\n";
  for (const auto& r : g.regions) {
    if (r.cell < 0) continue;
    const EmrCell& c = emr.cells[r.cell];
    s << "<path fill-rule=\"evenodd\" fill=\"" << hex_colour(c.kind) << "\" fill-opacity=\"0.45\" stroke=\"none\" d=\"";
    for (const auto& L : r.loops) {
      const auto pts = detail::loop_points(g, L);
      for (std::size_t i = 0; i < pts.size(); ++i) s << (i ? "L" : "M") << X(pts[i].x) << " " << Y(pts[i].y) << " ";
      s << "Z ";
    }
    s << "\"><title>cell " << c.id << " " << cell_kind_name(c.kind) << " of "
      << detail::escape_xml(c.component >= 0 && c.component < static_cast<int>(names.size()) ? names[c.component] : "?")
      << (c.order > 0 ? " C" + std::to_string(c.order) : "") << "</title></path>\n";
  }
  for (const auto& e : g.edges) {
    std::vector<Vec2> pts{g.vertices[e.vertices[0]]};
    pts.insert(pts.end(), e.shape.begin(), e.shape.end());
    pts.push_back(g.vertices[e.vertices[1]]);
    std::string style = "stroke=\"#222\" stroke-width=\"1\"";
    if (e.role == CellEdgeRole::kInterface) style = "stroke=\"#000\" stroke-width=\"2.5\"";
    else if (e.role == CellEdgeRole::kLinking || e.role == CellEdgeRole::kTransverse || e.role == CellEdgeRole::kCut)
      style = "stroke=\"#444\" stroke-width=\"1\" stroke-dasharray=\"5,3\"";
    else if (e.role == CellEdgeRole::kCoreRim) style = "stroke=\"#444\" stroke-width=\"1\" stroke-dasharray=\"1,3\"";
    else if (e.role == CellEdgeRole::kAxis) style = "stroke=\"#888\" stroke-width=\"1\" stroke-dasharray=\"8,4\"";
    s << "<polyline fill=\"none\" " << style << " points=\"";
    for (const Vec2& p : pts) s << X(p.x) << "," << Y(p.y) << " ";
    s << "\"/>\n";
  }
  for (const auto& col : emr.columns) {
    if (col.segments.empty()) continue;
    BBox cb;
    for (const auto& sg : col.segments)
      for (const auto& L : g.regions[sg.region].loops)
        for (const Vec2& p : detail::loop_points(g, L)) cb.extend({p.x, p.y, 0});
    s << "<rect x=\"" << X(cb.min.x) << "\" y=\"" << Y(cb.max.y) << "\" width=\"" << (cb.max.x - cb.min.x) * scale
      << "\" height=\"" << (cb.max.y - cb.min.y) * scale << "\" fill=\"none\" stroke=\"#1b5e20\" stroke-width=\"2\"/>\n";
    s << "<text x=\"" << X(cb.max.x) + 3 << "\" y=\"" << Y(cb.max.y) + 12 << "\" font-size=\"11\" fill=\"#1b5e20\">C"
      << col.order << " " << to_string(col.sweep) << "</text>\n";
  }
  // Legend.
  double ly = pad + 10;
  const double lx = w * scale + 2 * pad + 10;
  for (CellKind k : {CellKind::kRevolve, CellKind::kSector, CellKind::kCore, CellKind::kTransition, CellKind::kResidual}) {
    s << "<rect x=\"" << lx << "\" y=\"" << ly - 9 << "\" width=\"12\" height=\"12\" fill=\"" << hex_colour(k)
      << "\" fill-opacity=\"0.6\"/><text x=\"" << lx + 18 << "\" y=\"" << ly + 1 << "\" font-size=\"12\">"
      << cell_kind_name(k) << "</text>\n";
    ly += 18;
  }
  for (std::size_t c = 0; c < names.size(); ++c, ly += 16)
    s << "<text x=\"" << lx << "\" y=\"" << ly + 8 << "\" font-size=\"11\">" << c << ": " << detail::escape_xml(names[c]) << "</text>\n";
  s << "</svg>\n";
  return s.str();
}

}  // namespace symhex
