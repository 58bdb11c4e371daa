// Writers for the all-hex mesh: .vtu (appended raw binary), .msh 4.1 ASCII, Abaqus .inp.
// The hex node order of hex_mesh.h is the VTK / Gmsh / C3D8 order, so nodes are copied as is.
#include "symhex/io/write_hex_mesh.h"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "symhex/core/error.h"

namespace symhex {

namespace {

void validate(const HexMesh& mesh, const std::string& path) {
  const std::size_t n = mesh.nodes.size(), m = mesh.hexes.size();
  auto check_ids = [&](const std::vector<std::int32_t>& ids, const char* what) {
    if (!ids.empty() && ids.size() != m)
      throw InternalError(path + ": " + what + " has " + std::to_string(ids.size()) + " entries for " +
                          std::to_string(m) + " hexahedra");
  };
  check_ids(mesh.component_ids, "component_ids");
  check_ids(mesh.cell_ids, "cell_ids");
  check_ids(mesh.kind_ids, "kind_ids");
  for (std::size_t h = 0; h < m; ++h)
    for (std::uint32_t v : mesh.hexes[h])
      if (v >= n)
        throw InternalError(path + ": hexahedron " + std::to_string(h) + " references node " + std::to_string(v) +
                            ", only " + std::to_string(n) + " nodes");
  for (std::int32_t c : mesh.component_ids)
    if (c < 0) throw InternalError(path + ": negative component id " + std::to_string(c));
}

std::ofstream open_output(const std::string& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(path + ": cannot open for writing");
  return out;
}

void close_output(std::ofstream& out, const std::string& path) {
  out.close();
  if (!out) throw InputError(path + ": write failed (disk full?)");
}

/// Appends a number with the shortest representation that reads back exactly.
void append_number(std::string& s, double v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  s.append(buf, r.ptr);
}
void append_number(std::string& s, std::int64_t v) {
  char buf[24];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  s.append(buf, r.ptr);
}

/// A buffered text writer: flushes every few MB so a 1e6-hex mesh is not one huge string.
class TextSink {
 public:
  explicit TextSink(std::ofstream& out) : out_(out) { buf_.reserve(kFlush + 256); }
  ~TextSink() { flush(); }
  TextSink& operator<<(const char* s) { buf_ += s; return maybe_flush(); }
  TextSink& operator<<(const std::string& s) { buf_ += s; return maybe_flush(); }
  TextSink& operator<<(double v) { append_number(buf_, v); return maybe_flush(); }
  TextSink& operator<<(std::int64_t v) { append_number(buf_, v); return maybe_flush(); }
  TextSink& operator<<(std::size_t v) { append_number(buf_, static_cast<std::int64_t>(v)); return maybe_flush(); }
  TextSink& operator<<(std::uint32_t v) { append_number(buf_, static_cast<std::int64_t>(v)); return maybe_flush(); }
  TextSink& operator<<(int v) { append_number(buf_, static_cast<std::int64_t>(v)); return maybe_flush(); }
  TextSink& operator<<(char c) { buf_ += c; return maybe_flush(); }
  void flush() {
    out_.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
    buf_.clear();
  }

 private:
  static constexpr std::size_t kFlush = 1 << 22;
  TextSink& maybe_flush() {
    if (buf_.size() >= kFlush) flush();
    return *this;
  }
  std::ofstream& out_;
  std::string buf_;
};

int component_count(const HexMesh& mesh) {
  int n = static_cast<int>(mesh.component_names.size());
  for (std::int32_t c : mesh.component_ids) n = std::max(n, c + 1);
  return n;
}

std::string component_name(const HexMesh& mesh, int c) {
  if (c < static_cast<int>(mesh.component_names.size()) && !mesh.component_names[c].empty())
    return mesh.component_names[c];
  return "component_" + std::to_string(c);
}

// ---------------------------------------------------------------- VTU

template <class T>
void write_block(std::ofstream& out, const std::vector<T>& data) {
  const std::uint64_t bytes = data.size() * sizeof(T);
  out.write(reinterpret_cast<const char*>(&bytes), sizeof bytes);
  if (bytes) out.write(reinterpret_cast<const char*>(data.data()), static_cast<std::streamsize>(bytes));
}

bool is_little_endian() {
  const std::uint16_t one = 1;
  unsigned char b;
  std::memcpy(&b, &one, 1);
  return b == 1;
}

}  // namespace

void write_vtu(const std::string& path, const HexMesh& mesh) {
  validate(mesh, path);
  const std::size_t n = mesh.nodes.size(), m = mesh.hexes.size();

  std::vector<double> points(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    points[3 * i] = mesh.nodes[i].x;
    points[3 * i + 1] = mesh.nodes[i].y;
    points[3 * i + 2] = mesh.nodes[i].z;
  }
  std::vector<std::int64_t> connectivity(8 * m), offsets(m);
  for (std::size_t h = 0; h < m; ++h) {
    for (int k = 0; k < 8; ++k) connectivity[8 * h + k] = mesh.hexes[h][k];
    offsets[h] = static_cast<std::int64_t>(8 * (h + 1));
  }
  std::vector<std::uint8_t> types(m, 12);  // VTK_HEXAHEDRON

  struct IdArray { const char* name; const std::vector<std::int32_t>* ids; };
  std::vector<IdArray> id_arrays;
  if (!mesh.component_ids.empty()) id_arrays.push_back({"component_id", &mesh.component_ids});
  if (!mesh.cell_ids.empty()) id_arrays.push_back({"cell_id", &mesh.cell_ids});
  if (!mesh.kind_ids.empty()) id_arrays.push_back({"kind_id", &mesh.kind_ids});

  // Offsets into the appended section: every block is an 8-byte size followed by the data.
  std::uint64_t offset = 0;
  auto next_offset = [&](std::uint64_t bytes) {
    std::uint64_t o = offset;
    offset += 8 + bytes;
    return std::to_string(o);
  };
  std::string xml;
  xml += "<?xml version=\"1.0\"?>\n";
  if (!mesh.component_ids.empty()) {
    // VTK has no portable string arrays that meshio reads, so names ride in a comment that
    // read_hex_mesh understands and every XML reader ignores (percent-encoded: no "--").
    xml += "<!-- symhex component_names:";
    for (int c = 0; c < component_count(mesh); ++c) {
      xml += ' ';
      for (unsigned char ch : component_name(mesh, c)) {
        if (std::isalnum(ch) || ch == '_' || ch == '.') {
          xml += static_cast<char>(ch);
        } else {
          char hex[4];
          std::snprintf(hex, sizeof hex, "%%%02X", ch);
          xml += hex;
        }
      }
    }
    xml += " -->\n";
  }
  xml += std::string("<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"") +
         (is_little_endian() ? "LittleEndian" : "BigEndian") + "\" header_type=\"UInt64\">\n";
  xml += "  <UnstructuredGrid>\n";
  xml += "    <Piece NumberOfPoints=\"" + std::to_string(n) + "\" NumberOfCells=\"" + std::to_string(m) + "\">\n";
  xml += "      <Points>\n";
  xml += "        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" format=\"appended\" offset=\"" +
         next_offset(points.size() * 8) + "\"/>\n";
  xml += "      </Points>\n";
  xml += "      <Cells>\n";
  xml += "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"appended\" offset=\"" +
         next_offset(connectivity.size() * 8) + "\"/>\n";
  xml += "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"appended\" offset=\"" +
         next_offset(offsets.size() * 8) + "\"/>\n";
  xml += "        <DataArray type=\"UInt8\" Name=\"types\" format=\"appended\" offset=\"" + next_offset(types.size()) +
         "\"/>\n";
  xml += "      </Cells>\n";
  if (!id_arrays.empty()) {
    xml += "      <CellData>\n";
    for (const auto& a : id_arrays)
      xml += std::string("        <DataArray type=\"Int32\" Name=\"") + a.name + "\" format=\"appended\" offset=\"" +
             next_offset(a.ids->size() * 4) + "\"/>\n";
    xml += "      </CellData>\n";
  }
  xml += "    </Piece>\n";
  xml += "  </UnstructuredGrid>\n";
  xml += "  <AppendedData encoding=\"raw\">\n   _";

  std::ofstream out = open_output(path);
  out.write(xml.data(), static_cast<std::streamsize>(xml.size()));
  write_block(out, points);
  write_block(out, connectivity);
  write_block(out, offsets);
  write_block(out, types);
  for (const auto& a : id_arrays) write_block(out, *a.ids);
  // meshio strips everything after the last newline before </AppendedData>.
  const char tail[] = "\n  </AppendedData>\n</VTKFile>\n";
  out.write(tail, sizeof tail - 1);
  close_output(out, path);
}

// ---------------------------------------------------------------- MSH 4.1

void write_msh(const std::string& path, const HexMesh& mesh) {
  validate(mesh, path);
  const std::size_t n = mesh.nodes.size(), m = mesh.hexes.size();
  const bool has_components = !mesh.component_ids.empty();
  const int volumes = has_components ? std::max(1, component_count(mesh)) : 1;
  auto volume_of = [&](std::size_t h) { return has_components ? mesh.component_ids[h] : 0; };

  // Hexes grouped by volume (stable: ascending hex index inside each), nodes classified on the
  // lowest volume that uses them (unused nodes on volume 0).
  std::vector<std::vector<std::uint32_t>> hexes_of(volumes);
  std::vector<int> node_volume(n, volumes);
  for (std::size_t h = 0; h < m; ++h) {
    const int v = volume_of(h);
    hexes_of[v].push_back(static_cast<std::uint32_t>(h));
    for (std::uint32_t node : mesh.hexes[h]) node_volume[node] = std::min(node_volume[node], v);
  }
  std::vector<std::vector<std::uint32_t>> nodes_of(volumes);
  for (std::size_t i = 0; i < n; ++i) nodes_of[node_volume[i] == volumes ? 0 : node_volume[i]].push_back(static_cast<std::uint32_t>(i));

  std::ofstream out = open_output(path);
  TextSink s(out);
  s << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  if (has_components) {
    s << "$PhysicalNames\n" << volumes << '\n';
    for (int v = 0; v < volumes; ++v) {
      std::string name = component_name(mesh, v);
      std::replace(name.begin(), name.end(), '"', '\'');
      s << "3 " << (v + 1) << " \"" << name << "\"\n";
    }
    s << "$EndPhysicalNames\n";
  }
  // Entities: volumes only (a discrete model), each with its bounding box.
  s << "$Entities\n0 0 0 " << volumes << '\n';
  for (int v = 0; v < volumes; ++v) {
    Vec3 lo{0, 0, 0}, hi{0, 0, 0};
    bool first = true;
    for (std::uint32_t h : hexes_of[v])
      for (std::uint32_t node : mesh.hexes[h]) {
        const Vec3& p = mesh.nodes[node];
        if (first) { lo = hi = p; first = false; }
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
      }
    s << (v + 1) << ' ' << lo.x << ' ' << lo.y << ' ' << lo.z << ' ' << hi.x << ' ' << hi.y << ' ' << hi.z;
    if (has_components) s << " 1 " << (v + 1) << " 0\n";
    else s << " 0 0\n";
  }
  s << "$EndEntities\n";

  int node_blocks = 0;
  for (const auto& b : nodes_of) node_blocks += b.empty() ? 0 : 1;
  s << "$Nodes\n" << node_blocks << ' ' << n << ' ' << (n ? 1 : 0) << ' ' << n << '\n';
  for (int v = 0; v < volumes; ++v) {
    if (nodes_of[v].empty()) continue;
    s << "3 " << (v + 1) << " 0 " << nodes_of[v].size() << '\n';
    for (std::uint32_t i : nodes_of[v]) s << (i + 1) << '\n';
    for (std::uint32_t i : nodes_of[v]) {
      const Vec3& p = mesh.nodes[i];
      s << p.x << ' ' << p.y << ' ' << p.z << '\n';
    }
  }
  s << "$EndNodes\n";

  int element_blocks = 0;
  for (const auto& b : hexes_of) element_blocks += b.empty() ? 0 : 1;
  s << "$Elements\n" << element_blocks << ' ' << m << ' ' << (m ? 1 : 0) << ' ' << m << '\n';
  for (int v = 0; v < volumes; ++v) {
    if (hexes_of[v].empty()) continue;
    s << "3 " << (v + 1) << " 5 " << hexes_of[v].size() << '\n';
    for (std::uint32_t h : hexes_of[v]) {
      s << (h + 1);
      for (std::uint32_t node : mesh.hexes[h]) s << ' ' << (node + 1);
      s << '\n';
    }
  }
  s << "$EndElements\n";

  auto element_data = [&](const char* name, const std::vector<std::int32_t>& ids) {
    if (ids.empty() || m == 0) return;
    s << "$ElementData\n1\n\"" << name << "\"\n1\n0.0\n3\n0\n1\n" << m << '\n';
    for (std::size_t h = 0; h < m; ++h) s << (h + 1) << ' ' << static_cast<int>(ids[h]) << '\n';
    s << "$EndElementData\n";
  };
  element_data("cell_id", mesh.cell_ids);
  element_data("kind_id", mesh.kind_ids);
  s.flush();
  close_output(out, path);
}

// ---------------------------------------------------------------- Abaqus

namespace {
std::string abaqus_name(const std::string& raw, int c, std::set<std::string>& used) {
  std::string name;
  for (char ch : raw) name += (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_') ? ch : '_';
  if (name.empty()) name = "COMPONENT_" + std::to_string(c);
  if (!std::isalpha(static_cast<unsigned char>(name[0]))) name = "C_" + name;
  if (name.size() > 72) name.resize(72);  // Abaqus: labels up to 80 characters
  std::string unique = name;
  for (int k = 2; used.count(unique); ++k) unique = name + "_" + std::to_string(k);
  used.insert(unique);
  return unique;
}
}  // namespace

void write_inp(const std::string& path, const HexMesh& mesh) {
  validate(mesh, path);
  const std::size_t n = mesh.nodes.size(), m = mesh.hexes.size();
  std::ofstream out = open_output(path);
  TextSink s(out);
  s << "*HEADING\nsymhex hex mesh: " << n << " nodes, " << m << " C3D8 elements\n";
  s << "*NODE\n";
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = mesh.nodes[i];
    s << (i + 1) << ", " << p.x << ", " << p.y << ", " << p.z << '\n';
  }
  s << "*ELEMENT, TYPE=C3D8\n";
  for (std::size_t h = 0; h < m; ++h) {
    s << (h + 1);
    for (std::uint32_t node : mesh.hexes[h]) s << ", " << (node + 1);
    s << '\n';
  }
  if (!mesh.component_ids.empty()) {
    const int count = component_count(mesh);
    std::vector<std::vector<std::size_t>> members(count);
    for (std::size_t h = 0; h < m; ++h) members[mesh.component_ids[h]].push_back(h + 1);
    std::set<std::string> used;
    for (int c = 0; c < count; ++c) {
      const std::string raw = c < static_cast<int>(mesh.component_names.size()) ? mesh.component_names[c] : "";
      s << "*ELSET, ELSET=" << abaqus_name(raw, c, used) << '\n';
      for (std::size_t k = 0; k < members[c].size(); ++k) {
        s << members[c][k];
        s << ((k % 16 == 15 || k + 1 == members[c].size()) ? "\n" : ", ");
      }
    }
  }
  s.flush();
  close_output(out, path);
}

void write_hex_mesh(const std::string& path, const HexMesh& mesh) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".vtu") return write_vtu(path, mesh);
  if (ext == ".msh") return write_msh(path, mesh);
  if (ext == ".inp") return write_inp(path, mesh);
  throw UsageError(path + ": unknown hex mesh format '" + ext + "' (expected .vtu, .msh or .inp)");
}

}  // namespace symhex
