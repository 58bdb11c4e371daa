#include "symhex/io/write_classified_vtp.h"

#include <fstream>
#include <sstream>

#include "symhex/core/error.h"

namespace symhex {

std::array<unsigned char, 3> class_colour(SymmetryClass cls, int instance) {
  switch (cls) {
    case SymmetryClass::kAxisymmetric: return {44, 160, 44};
    case SymmetryClass::kPseudoAxisymmetric: return {31, 119, 180};
    case SymmetryClass::kCyclic: return instance == 0 ? std::array<unsigned char, 3>{214, 39, 40}
                                                      : std::array<unsigned char, 3>{160, 160, 160};
    case SymmetryClass::kNonAxisymmetric: return {255, 215, 0};
  }
  return {255, 215, 0};
}

void write_classified_vtp(const std::string& path, const Assembly& assembly, const ClassifyResult& result) {
  if (result.components.size() != assembly.components.size())
    throw InternalError(path + ": classification has " + std::to_string(result.components.size()) +
                        " components, the assembly " + std::to_string(assembly.components.size()));
  std::size_t npoints = 0, ntris = 0;
  for (std::size_t c = 0; c < assembly.components.size(); ++c) {
    const TriangleMesh& m = assembly.components[c].mesh;
    if (result.components[c].triangle_face.size() != m.triangles.size())
      throw InternalError(path + ": component '" + assembly.components[c].name + "' has " +
                          std::to_string(m.triangles.size()) + " triangles, its classification " +
                          std::to_string(result.components[c].triangle_face.size()));
    npoints += m.vertices.size();
    ntris += m.triangles.size();
  }
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot open for writing");
  out.precision(17);
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
         "<PolyData>\n<Piece NumberOfPoints=\""
      << npoints << "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"" << ntris
      << "\">\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Component& c : assembly.components)
    for (const Vec3& v : c.mesh.vertices) out << v.x << ' ' << v.y << ' ' << v.z << '\n';
  out << "</DataArray>\n</Points>\n<Polys>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  std::size_t base = 0;
  for (const Component& c : assembly.components) {
    for (const auto& t : c.mesh.triangles) out << base + t[0] << ' ' << base + t[1] << ' ' << base + t[2] << '\n';
    base += c.mesh.vertices.size();
  }
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t t = 1; t <= ntris; ++t) out << 3 * t << (t % 16 == 0 ? '\n' : ' ');
  out << "\n</DataArray>\n</Polys>\n<CellData Scalars=\"class\">\n";
  auto int_array = [&](const char* name, auto value) {
    out << "<DataArray type=\"Int32\" Name=\"" << name << "\" format=\"ascii\">\n";
    std::size_t k = 0;
    for (std::size_t c = 0; c < assembly.components.size(); ++c) {
      const ComponentSymmetry& cs = result.components[c];
      for (std::size_t t = 0; t < cs.triangle_face.size(); ++t)
        out << value(c, cs, cs.faces[cs.triangle_face[t]]) << (++k % 20 == 0 ? '\n' : ' ');
    }
    out << "\n</DataArray>\n";
  };
  int_array("component", [](std::size_t c, const ComponentSymmetry&, const ClassifiedFace&) { return static_cast<int>(c); });
  int_array("face", [](std::size_t, const ComponentSymmetry&, const ClassifiedFace& f) { return f.id; });
  int_array("class", [](std::size_t, const ComponentSymmetry&, const ClassifiedFace& f) { return static_cast<int>(f.cls); });
  int_array("group", [](std::size_t, const ComponentSymmetry&, const ClassifiedFace& f) { return f.group; });
  int_array("instance", [](std::size_t, const ComponentSymmetry&, const ClassifiedFace& f) { return f.instance; });
  int_array("order", [](std::size_t, const ComponentSymmetry& cs, const ClassifiedFace& f) {
    return f.group >= 0 ? cs.groups[f.group].order : 0;
  });
  out << "<DataArray type=\"UInt8\" Name=\"colour\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const ComponentSymmetry& cs : result.components)
    for (int fid : cs.triangle_face) {
      const ClassifiedFace& f = cs.faces[fid];
      const auto col = class_colour(f.cls, f.instance);
      out << int(col[0]) << ' ' << int(col[1]) << ' ' << int(col[2]) << '\n';
    }
  out << "</DataArray>\n</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  out.flush();
  if (!out) throw InputError(path + ": write failed (disk full?)");
}

}  // namespace symhex
