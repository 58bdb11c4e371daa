#include "symhex/io/write_quad_mesh.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "symhex/core/error.h"
#include "symhex/quadmesh/measure_quad_quality.h"

namespace symhex {

namespace {

void check_mesh(const QuadMesh& mesh) {
  if (!mesh.region_ids.empty() && mesh.region_ids.size() != mesh.quads.size())
    throw InternalError("quad mesh: region_ids has " + std::to_string(mesh.region_ids.size()) + " entries for " +
                        std::to_string(mesh.quads.size()) + " quads");
  for (std::size_t q = 0; q < mesh.quads.size(); ++q)
    for (auto v : mesh.quads[q])
      if (v >= mesh.nodes.size()) throw InternalError("quad mesh: quad " + std::to_string(q) + " references node " +
                                                      std::to_string(v) + " out of range");
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw InputError(path + ": cannot write");
}

}  // namespace

void write_quad_mesh_vtu(const std::string& path, const QuadMesh& mesh) {
  check_mesh(mesh);
  std::string s;
  s.reserve(mesh.nodes.size() * 48 + mesh.quads.size() * 64 + 1024);
  char buf[128];
  s += "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
       "  <UnstructuredGrid>\n";
  s += "    <Piece NumberOfPoints=\"" + std::to_string(mesh.nodes.size()) + "\" NumberOfCells=\"" +
       std::to_string(mesh.quads.size()) + "\">\n";
  s += "      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Vec2& p : mesh.nodes) {
    std::snprintf(buf, sizeof buf, "%.17g %.17g 0\n", p.x, p.y);
    s += buf;
  }
  s += "        </DataArray>\n      </Points>\n      <Cells>\n"
       "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const Quad& q : mesh.quads) {
    std::snprintf(buf, sizeof buf, "%u %u %u %u\n", q[0], q[1], q[2], q[3]);
    s += buf;
  }
  s += "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t q = 0; q < mesh.quads.size(); ++q) s += std::to_string(4 * (q + 1)) + "\n";
  s += "        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t q = 0; q < mesh.quads.size(); ++q) s += "9\n";
  s += "        </DataArray>\n      </Cells>\n      <CellData>\n";
  if (!mesh.region_ids.empty()) {
    s += "        <DataArray type=\"Int32\" Name=\"region_id\" format=\"ascii\">\n";
    for (auto r : mesh.region_ids) s += std::to_string(r) + "\n";
    s += "        </DataArray>\n";
  }
  s += "        <DataArray type=\"Float64\" Name=\"scaled_jacobian\" format=\"ascii\">\n";
  for (std::size_t q = 0; q < mesh.quads.size(); ++q) {
    std::snprintf(buf, sizeof buf, "%.6g\n", compute_scaled_jacobian(mesh, q));
    s += buf;
  }
  s += "        </DataArray>\n      </CellData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  write_file(path, s);
}

void write_quad_mesh_svg(const std::string& path, const QuadMesh& mesh, double width_px) {
  check_mesh(mesh);
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const Vec2& p : mesh.nodes) {
    x0 = std::min(x0, p.x); y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x); y1 = std::max(y1, p.y);
  }
  if (mesh.nodes.empty()) x0 = y0 = 0, x1 = y1 = 1;
  const double span = std::max({x1 - x0, y1 - y0, 1e-300});
  const double scale = width_px / span, margin = 10;
  const double w = (x1 - x0) * scale + 2 * margin, h = (y1 - y0) * scale + 2 * margin;
  static const char* kPalette[] = {"#cfe2f3", "#d9ead3", "#fff2cc", "#f4cccc", "#d9d2e9", "#fce5cd", "#d0e0e3", "#ead1dc"};
  std::string s;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.3f %.3f\">\n", w, h, w, h);
  s += buf;
  const double stroke = std::clamp(0.6 * std::sqrt(w * h / std::max<std::size_t>(mesh.quads.size(), 1)) / 10, 0.05, 1.0);
  std::snprintf(buf, sizeof buf, "<g stroke=\"#333333\" stroke-width=\"%.3f\" stroke-linejoin=\"round\">\n", stroke);
  s += buf;
  for (std::size_t q = 0; q < mesh.quads.size(); ++q) {
    int r = mesh.region_ids.empty() ? 0 : mesh.region_ids[q];
    const char* fill = compute_scaled_jacobian(mesh, q) <= 0 ? "#ff0000" : kPalette[((r % 8) + 8) % 8];
    s += "<polygon points=\"";
    for (int k = 0; k < 4; ++k) {
      const Vec2& p = mesh.nodes[mesh.quads[q][static_cast<std::size_t>(k)]];
      std::snprintf(buf, sizeof buf, "%s%.3f,%.3f", k ? " " : "", margin + (p.x - x0) * scale, margin + (y1 - p.y) * scale);
      s += buf;
    }
    s += "\" fill=\"";
    s += fill;
    s += "\"/>\n";
  }
  s += "</g>\n</svg>\n";
  write_file(path, s);
}

}  // namespace symhex
