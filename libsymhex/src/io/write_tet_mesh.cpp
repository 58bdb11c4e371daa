#include "symhex/io/write_tet_mesh.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "symhex/core/error.h"

namespace symhex {
namespace {

// VTK's binary inline format: base64 of (UInt64 byte count, raw little-endian bytes).
void append_base64(std::string& out, const unsigned char* data, std::size_t size) {
  static const char kTable[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::size_t i = 0;
  for (; i + 2 < size; i += 3) {
    const std::uint32_t v = (std::uint32_t(data[i]) << 16) | (std::uint32_t(data[i + 1]) << 8) | data[i + 2];
    out += kTable[(v >> 18) & 63];
    out += kTable[(v >> 12) & 63];
    out += kTable[(v >> 6) & 63];
    out += kTable[v & 63];
  }
  if (i < size) {
    std::uint32_t v = std::uint32_t(data[i]) << 16;
    if (i + 1 < size) v |= std::uint32_t(data[i + 1]) << 8;
    out += kTable[(v >> 18) & 63];
    out += kTable[(v >> 12) & 63];
    out += i + 1 < size ? kTable[(v >> 6) & 63] : '=';
    out += '=';
  }
}

template <class T>
std::string encode_block(const std::vector<T>& values) {
  const std::uint64_t bytes = values.size() * sizeof(T);
  std::vector<unsigned char> raw(sizeof bytes + bytes);
  std::memcpy(raw.data(), &bytes, sizeof bytes);  // x86-64 and aarch64: little-endian
  if (bytes) std::memcpy(raw.data() + sizeof bytes, values.data(), bytes);
  std::string out;
  out.reserve(raw.size() * 4 / 3 + 4);
  append_base64(out, raw.data(), raw.size());
  return out;
}

template <class T>
void write_array(std::ofstream& f, const char* type, const char* name, int components,
                 const std::vector<T>& values) {
  f << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\"";
  if (components > 1) f << " NumberOfComponents=\"" << components << "\"";
  f << " format=\"binary\">\n          " << encode_block(values) << "\n        </DataArray>\n";
}

}  // namespace

void write_tet_mesh(const std::string& path, const TetMesh& mesh) {
  const std::size_t n_nodes = mesh.nodes.size(), n_tets = mesh.tets.size();
  std::vector<double> points;
  points.reserve(3 * n_nodes);
  for (const Vec3& p : mesh.nodes) {
    points.push_back(p.x);
    points.push_back(p.y);
    points.push_back(p.z);
  }
  std::vector<std::int64_t> connectivity, offsets;
  connectivity.reserve(4 * n_tets);
  offsets.reserve(n_tets);
  for (std::size_t t = 0; t < n_tets; ++t) {
    for (std::uint32_t v : mesh.tets[t]) {
      if (v >= n_nodes)
        throw InternalError("write_tet_mesh: tet " + std::to_string(t) + " references node " +
                            std::to_string(v) + ", only " + std::to_string(n_nodes) + " nodes");
      connectivity.push_back(v);
    }
    offsets.push_back(static_cast<std::int64_t>(4 * (t + 1)));
  }
  const std::vector<std::uint8_t> types(n_tets, 10);  // VTK_TETRA

  std::ofstream f(path, std::ios::binary);
  if (!f) throw InputError(path + ": cannot open for writing");
  f << "<?xml version=\"1.0\"?>\n"
       "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
       "  <UnstructuredGrid>\n"
    << "    <Piece NumberOfPoints=\"" << n_nodes << "\" NumberOfCells=\"" << n_tets << "\">\n"
    << "      <Points>\n";
  write_array(f, "Float64", "Points", 3, points);
  f << "      </Points>\n      <Cells>\n";
  write_array(f, "Int64", "connectivity", 1, connectivity);
  write_array(f, "Int64", "offsets", 1, offsets);
  write_array(f, "UInt8", "types", 1, types);
  f << "      </Cells>\n";
  if (mesh.component_ids.size() == n_tets && n_tets > 0) {
    f << "      <CellData Scalars=\"component_id\">\n";
    write_array(f, "Int32", "component_id", 1, mesh.component_ids);
    f << "      </CellData>\n";
  }
  f << "    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  f.close();
  if (!f) throw InputError(path + ": write failed (disk full?)");
}

}  // namespace symhex
