// DIR/imprinted.vtp: every component's surface with the triangles in contact split along
// the imprints (the contact pieces, and the rest of the triangle as convex polygons: a convex
// polygon minus a convex polygon is the union of its parts beyond each edge).
#include <cmath>
#include <fstream>
#include <map>

#include "symhex/core/error.h"
#include "symhex/interfaces/find_interfaces.h"

namespace symhex {
namespace {

using Poly2 = std::vector<Vec2>;

Poly2 clip_side(const Poly2& poly, Vec2 a, Vec2 b, bool left) {
  Poly2 out;
  const Vec2 d = b - a;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 p = poly[i], q = poly[(i + 1) % poly.size()];
    double sp = cross(d, p - a), sq = cross(d, q - a);
    if (!left) { sp = -sp; sq = -sq; }
    if (sp >= 0) out.push_back(p);
    if ((sp >= 0) != (sq >= 0)) out.push_back(p + (q - p) * (sp / (sp - sq)));
  }
  return out;
}

double signed_area(const Poly2& p) {
  double s = 0;
  for (std::size_t i = 0; i < p.size(); ++i) s += cross(p[i], p[(i + 1) % p.size()]);
  return 0.5 * s;
}

struct Cell {
  std::vector<Vec3> points;
  int component, triangle, interface, face;
};

}  // namespace

void write_imprinted_vtp(const std::string& path, const Assembly& assembly, const ClassifyResult& classification,
                         const InterfaceResult& result) {
  if (!result.partial_zones.empty()) {  // pieces of one window only: the whole turn's first
    InterfaceResult whole = result;
    complete_contact_pieces(assembly, classification, whole);
    write_imprinted_vtp(path, assembly, classification, whole);
    return;
  }
  std::map<std::pair<int, int>, std::vector<const ContactPiece*>> by_triangle;
  for (const ContactPiece& p : result.pieces) by_triangle[{p.component, p.triangle}].push_back(&p);
  const double min_area = 1e-14 * assembly.bbox().diagonal() * assembly.bbox().diagonal();
  std::vector<Cell> cells;
  for (std::size_t c = 0; c < assembly.components.size(); ++c) {
    const TriangleMesh& m = assembly.components[c].mesh;
    const auto& tf = classification.components[c].triangle_face;
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      const Vec3 a = m.vertices[m.triangles[t][0]], b = m.vertices[m.triangles[t][1]], d = m.vertices[m.triangles[t][2]];
      const int face = t < tf.size() ? tf[t] : -1;
      auto it = by_triangle.find({static_cast<int>(c), static_cast<int>(t)});
      const Vec3 nraw = cross(b - a, d - a);
      if (it == by_triangle.end() || squared_norm(nraw) == 0) {
        cells.push_back({{a, b, d}, static_cast<int>(c), static_cast<int>(t), -1, face});
        continue;
      }
      const Vec3 n = normalized(nraw), u = normalized(b - a), v = cross(n, u);
      auto to2 = [&](const Vec3& p) { return Vec2{dot(p - a, u), dot(p - a, v)}; };
      auto to3 = [&](const Vec2& q) { return a + u * q.x + v * q.y; };
      std::vector<Poly2> rest{{to2(a), to2(b), to2(d)}};
      for (const ContactPiece* piece : it->second) {
        Poly2 p;
        for (const Vec3& q : piece->polygon) p.push_back(to2(q));
        if (signed_area(p) < 0) std::reverse(p.begin(), p.end());
        std::vector<Vec3> pts;
        for (const Vec2& q : p) pts.push_back(to3(q));
        cells.push_back({pts, static_cast<int>(c), static_cast<int>(t), piece->interface, face});
        std::vector<Poly2> next;
        for (Poly2 s : rest) {
          for (std::size_t i = 0; i < p.size() && s.size() >= 3; ++i) {
            const Vec2 e0 = p[i], e1 = p[(i + 1) % p.size()];
            // A repeated vertex (clipping keeps points on a cutting line) has no side.
            if (dot(e1 - e0, e1 - e0) <= min_area) continue;
            Poly2 outside = clip_side(s, e0, e1, false);
            if (outside.size() >= 3 && std::fabs(signed_area(outside)) > min_area) next.push_back(outside);
            s = clip_side(s, e0, e1, true);
          }
        }
        rest.swap(next);
      }
      for (const Poly2& s : rest) {
        std::vector<Vec3> pts;
        for (const Vec2& q : s) pts.push_back(to3(q));
        cells.push_back({pts, static_cast<int>(c), static_cast<int>(t), -1, face});
      }
    }
  }
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot open for writing");
  out.precision(17);
  std::size_t npoints = 0;
  for (const Cell& c : cells) npoints += c.points.size();
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
         "<PolyData>\n<Piece NumberOfPoints=\""
      << npoints << "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"" << cells.size()
      << "\">\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Cell& c : cells)
    for (const Vec3& p : c.points) out << p.x << ' ' << p.y << ' ' << p.z << '\n';
  out << "</DataArray>\n</Points>\n<Polys>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  std::size_t base = 0;
  for (const Cell& c : cells) {
    for (std::size_t i = 0; i < c.points.size(); ++i) out << base + i << (i + 1 == c.points.size() ? '\n' : ' ');
    base += c.points.size();
  }
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  base = 0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    base += cells[i].points.size();
    out << base << ((i + 1) % 16 == 0 ? '\n' : ' ');
  }
  out << "\n</DataArray>\n</Polys>\n<CellData Scalars=\"interface\">\n";
  auto array = [&](const char* name, auto value) {
    out << "<DataArray type=\"Int32\" Name=\"" << name << "\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < cells.size(); ++i) out << value(cells[i]) << ((i + 1) % 20 == 0 ? '\n' : ' ');
    out << "\n</DataArray>\n";
  };
  array("component", [](const Cell& c) { return c.component; });
  array("triangle", [](const Cell& c) { return c.triangle; });
  array("interface", [](const Cell& c) { return c.interface; });
  array("face", [](const Cell& c) { return c.face; });
  out << "</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  if (!out) throw InputError(path + ": write failed");
}

}  // namespace symhex
