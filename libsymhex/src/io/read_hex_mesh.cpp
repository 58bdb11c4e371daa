// Readers for hex meshes written by symhex, meshio, ParaView/VTK or Gmsh: .vtu and .msh 4.1.
// Small hand-written parsers: the VTU subset is a handful of tags plus (appended) binary blocks,
// and MSH 4.1 ASCII is whitespace separated with one element per line.
#include "symhex/io/read_hex_mesh.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "symhex/core/error.h"

namespace symhex {

namespace {

std::string read_whole_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path + ": no such file");
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a folder, not a mesh file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open");
  std::string data;
  in.seekg(0, std::ios::end);
  const auto size = in.tellg();
  in.seekg(0, std::ios::beg);
  data.resize(static_cast<std::size_t>(size));
  if (size > 0) in.read(&data[0], size);
  if (!in) throw InputError(path + ": read failed");
  return data;
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

// ================================================================ VTU

/// A numeric DataArray decoded to one of two value vectors.
struct Values {
  bool floating = false;
  std::vector<double> f;
  std::vector<std::int64_t> i;
  std::size_t size() const { return floating ? f.size() : i.size(); }
  double as_double(std::size_t k) const { return floating ? f[k] : static_cast<double>(i[k]); }
  std::int64_t as_int(std::size_t k) const { return floating ? static_cast<std::int64_t>(f[k]) : i[k]; }
};

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string_view text;  ///< character content (only kept for DataArray)
  std::string parent;     ///< enclosing element name
  std::size_t piece = 0;  ///< index of the enclosing Piece
  std::string attribute(const std::string& key, const std::string& fallback = "") const {
    auto it = attributes.find(key);
    return it == attributes.end() ? fallback : it->second;
  }
};

struct VtuPiece {
  std::size_t points = 0, cells = 0;
};

class VtuReader {
 public:
  VtuReader(const std::string& path, std::string data) : path_(path), data_(std::move(data)) {}

  HexMesh read(ReadHexMeshInfo* info);

 private:
  [[noreturn]] void fail(const std::string& what) const { throw InputError(path_ + ": " + what); }
  void parse_xml();
  Values decode(const XmlElement& array);
  std::string decode_base64(std::string_view text) const;
  std::string inflate_blocks(const std::string& header, std::string_view blocks, const std::string& name) const;
  std::uint64_t header_word(const char* p) const;
  Values convert(const std::string& bytes, const std::string& type, const std::string& name) const;

  std::string path_, data_;
  std::map<std::string, std::string> root_;
  std::vector<VtuPiece> pieces_;
  std::vector<XmlElement> arrays_;
  std::vector<std::string> names_;  ///< component names from symhex's comment
  std::size_t appended_begin_ = std::string::npos;  ///< first byte after the '_'
  std::size_t appended_end_ = std::string::npos;    ///< '<' of </AppendedData> (base64 only)
  std::string appended_encoding_;
  std::size_t header_bytes_ = 4;
  bool compressed_ = false;
  bool swap_ = false;
  std::string format_;
};

std::map<std::string, std::string> parse_attributes(std::string_view s) {
  std::map<std::string, std::string> a;
  std::size_t p = 0;
  while (p < s.size()) {
    while (p < s.size() && is_space(s[p])) ++p;
    std::size_t k0 = p;
    while (p < s.size() && s[p] != '=' && !is_space(s[p])) ++p;
    std::string key(s.substr(k0, p - k0));
    while (p < s.size() && is_space(s[p])) ++p;
    if (p >= s.size() || s[p] != '=') break;
    ++p;
    while (p < s.size() && is_space(s[p])) ++p;
    if (p >= s.size() || (s[p] != '"' && s[p] != '\'')) break;
    const char q = s[p++];
    std::size_t v0 = p;
    while (p < s.size() && s[p] != q) ++p;
    a[key] = std::string(s.substr(v0, p - v0));
    ++p;
  }
  return a;
}

void VtuReader::parse_xml() {
  const std::size_t end = data_.size();
  std::vector<std::string> stack;
  std::size_t pos = 0;
  XmlElement* open_array = nullptr;
  std::size_t open_text = 0;
  while (pos < end) {
    std::size_t lt = data_.find('<', pos);
    if (lt == std::string::npos) break;
    if (data_.compare(lt, 4, "<!--") == 0) {
      std::size_t e = data_.find("-->", lt);
      if (e == std::string::npos) fail("unterminated XML comment");
      const std::string kNames = "<!-- symhex component_names:";
      if (data_.compare(lt, kNames.size(), kNames) == 0) {
        std::istringstream words(data_.substr(lt + kNames.size(), e - lt - kNames.size()));
        std::string w;
        while (words >> w) {
          std::string name;
          for (std::size_t k = 0; k < w.size(); ++k) {
            if (w[k] == '%' && k + 2 < w.size()) {
              name += static_cast<char>(std::stoi(w.substr(k + 1, 2), nullptr, 16));
              k += 2;
            } else {
              name += w[k];
            }
          }
          names_.push_back(name);
        }
      }
      pos = e + 3;
      continue;
    }
    if (data_.compare(lt, 2, "<?") == 0) {
      std::size_t e = data_.find("?>", lt);
      if (e == std::string::npos) fail("unterminated XML declaration");
      pos = e + 2;
      continue;
    }
    std::size_t gt = data_.find('>', lt);
    if (gt == std::string::npos) fail("unterminated XML tag");
    std::string_view tag(data_.data() + lt + 1, gt - lt - 1);
    if (!tag.empty() && tag[0] == '/') {
      std::string name(tag.substr(1));
      while (!name.empty() && is_space(name.back())) name.pop_back();
      if (name == "DataArray" && open_array) {
        open_array->text = std::string_view(data_.data() + open_text, lt - open_text);
        open_array = nullptr;
      }
      if (!stack.empty()) stack.pop_back();
      pos = gt + 1;
      continue;
    }
    const bool self_closing = !tag.empty() && tag.back() == '/';
    if (self_closing) tag.remove_suffix(1);
    std::size_t name_end = 0;
    while (name_end < tag.size() && !is_space(tag[name_end])) ++name_end;
    XmlElement el;
    el.name = std::string(tag.substr(0, name_end));
    el.attributes = parse_attributes(tag.substr(name_end));
    el.parent = stack.empty() ? "" : stack.back();
    el.piece = pieces_.empty() ? 0 : pieces_.size() - 1;
    if (el.name == "VTKFile") {
      root_ = el.attributes;
    } else if (el.name == "Piece") {
      VtuPiece p;
      auto number = [&](const char* key) {
        const std::string v = el.attribute(key, "0");
        std::uint64_t x = 0;
        auto r = std::from_chars(v.data(), v.data() + v.size(), x);
        if (r.ec != std::errc()) fail(std::string("Piece ") + key + " '" + v + "' is not a count");
        return static_cast<std::size_t>(x);
      };
      p.points = number("NumberOfPoints");
      p.cells = number("NumberOfCells");
      pieces_.push_back(p);
    } else if (el.name == "AppendedData") {
      appended_encoding_ = el.attribute("encoding", "raw");
      std::size_t underscore = data_.find('_', gt + 1);
      if (underscore == std::string::npos) fail("AppendedData without the leading '_'");
      appended_begin_ = underscore + 1;
      if (appended_encoding_ == "base64") {
        appended_end_ = data_.find('<', appended_begin_);
        if (appended_end_ == std::string::npos) appended_end_ = end;
      }
      return;  // raw bytes follow: nothing after this is XML we need
    } else if (el.name == "DataArray") {
      arrays_.push_back(el);
      if (!self_closing) {
        open_array = &arrays_.back();
        open_text = gt + 1;
      }
    }
    if (!self_closing) stack.push_back(el.name);
    pos = gt + 1;
  }
}

std::string VtuReader::decode_base64(std::string_view text) const {
  static const auto table = [] {
    std::array<int, 256> t{};
    t.fill(-1);
    const char* a = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for (int k = 0; k < 64; ++k) t[static_cast<unsigned char>(a[k])] = k;
    return t;
  }();
  std::string out;
  out.reserve(text.size() / 4 * 3 + 3);
  std::uint32_t acc = 0;
  int bits = 0;
  for (char c : text) {
    if (c == '=') { acc = 0; bits = 0; continue; }  // padding ends a group (VTK may concatenate groups)
    const int v = table[static_cast<unsigned char>(c)];
    if (v < 0) {
      if (is_space(c)) continue;
      fail(std::string("invalid base64 character '") + c + "'");
    }
    acc = (acc << 6) | static_cast<std::uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<char>((acc >> bits) & 0xFF));
    }
  }
  return out;
}

std::uint64_t VtuReader::header_word(const char* p) const {
  unsigned char b[8] = {};
  std::memcpy(b, p, header_bytes_);
  if (swap_) std::reverse(b, b + header_bytes_);
  if (header_bytes_ == 4) {
    std::uint32_t v;
    std::memcpy(&v, b, 4);
    return v;
  }
  std::uint64_t v;
  std::memcpy(&v, b, 8);
  return v;
}

std::string VtuReader::inflate_blocks(const std::string& header, std::string_view blocks, const std::string& name) const {
  const std::uint64_t nb = header_word(header.data());
  const std::uint64_t block_size = header_word(header.data() + header_bytes_);
  const std::uint64_t last_size = header_word(header.data() + 2 * header_bytes_);
  std::string out;
  std::size_t at = 0;
  for (std::uint64_t b = 0; b < nb; ++b) {
    const std::uint64_t csize = header_word(header.data() + (3 + b) * header_bytes_);
    const std::uint64_t usize = (b + 1 == nb && last_size != 0) ? last_size : block_size;
    if (at + csize > blocks.size()) fail("DataArray '" + name + "': compressed block " + std::to_string(b) + " is truncated");
    const std::size_t base = out.size();
    out.resize(base + usize);
    uLongf dest = static_cast<uLongf>(usize);
    int rc = uncompress(reinterpret_cast<Bytef*>(&out[base]), &dest, reinterpret_cast<const Bytef*>(blocks.data() + at),
                        static_cast<uLong>(csize));
    if (rc != Z_OK || dest != usize) fail("DataArray '" + name + "': zlib block " + std::to_string(b) + " does not inflate");
    at += csize;
  }
  return out;
}

Values VtuReader::convert(const std::string& bytes, const std::string& type, const std::string& name) const {
  Values v;
  auto take = [&](auto tag, auto& dst) {
    using T = decltype(tag);
    const std::size_t n = bytes.size() / sizeof(T);
    if (bytes.size() % sizeof(T)) fail("DataArray '" + name + "': " + std::to_string(bytes.size()) + " bytes is not a whole number of " + type);
    dst.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      unsigned char b[sizeof(T)];
      std::memcpy(b, bytes.data() + k * sizeof(T), sizeof(T));
      if (swap_) std::reverse(b, b + sizeof(T));
      T x;
      std::memcpy(&x, b, sizeof(T));
      dst[k] = static_cast<typename std::decay_t<decltype(dst)>::value_type>(x);
    }
  };
  if (type == "Float64") { v.floating = true; take(double{}, v.f); }
  else if (type == "Float32") { v.floating = true; take(float{}, v.f); }
  else if (type == "Int8") take(std::int8_t{}, v.i);
  else if (type == "UInt8") take(std::uint8_t{}, v.i);
  else if (type == "Int16") take(std::int16_t{}, v.i);
  else if (type == "UInt16") take(std::uint16_t{}, v.i);
  else if (type == "Int32") take(std::int32_t{}, v.i);
  else if (type == "UInt32") take(std::uint32_t{}, v.i);
  else if (type == "Int64") take(std::int64_t{}, v.i);
  else if (type == "UInt64") take(std::uint64_t{}, v.i);
  else fail("DataArray '" + name + "': unsupported type '" + type + "'");
  return v;
}

Values VtuReader::decode(const XmlElement& array) {
  const std::string name = array.attribute("Name", "?");
  const std::string type = array.attribute("type");
  const std::string format = array.attribute("format", "ascii");
  if (format == "ascii") {
    Values v;
    v.floating = type == "Float32" || type == "Float64";
    const char* p = array.text.data();
    const char* e = p + array.text.size();
    while (true) {
      while (p < e && is_space(*p)) ++p;
      if (p >= e) break;
      const char* t = p;
      while (p < e && !is_space(*p)) ++p;
      if (v.floating) {
        double x;
        auto r = std::from_chars(t, p, x);
        if (r.ec != std::errc() || r.ptr != p) {
          // from_chars rejects "inf"/"nan" spellings some writers use; strtod accepts them.
          std::string tok(t, p);
          char* endp = nullptr;
          x = std::strtod(tok.c_str(), &endp);
          if (endp == tok.c_str() || *endp) fail("DataArray '" + name + "': '" + tok + "' is not a number");
        }
        v.f.push_back(x);
      } else {
        std::int64_t x;
        auto r = std::from_chars(t, p, x);
        if (r.ec != std::errc() || r.ptr != p) fail("DataArray '" + name + "': '" + std::string(t, p) + "' is not an integer");
        v.i.push_back(x);
      }
    }
    return v;
  }
  std::string bytes;
  auto from_base64 = [&](std::string_view text) {
    // Header and data may be encoded together (VTK/meshio uncompressed) or separately (always
    // for compressed data); a padded first group tells which.
    std::string compact;
    compact.reserve(text.size());
    for (char c : text) if (!is_space(c)) compact.push_back(c);
    const std::size_t one = (header_bytes_ + 2) / 3 * 4;
    if (compact.size() < one) fail("DataArray '" + name + "': binary data too short");
    if (!compressed_) {
      if (compact[one - 1] == '=') {
        std::string h = decode_base64(std::string_view(compact).substr(0, one));
        const std::uint64_t n = header_word(h.data());
        bytes = decode_base64(std::string_view(compact).substr(one));
        if (bytes.size() < n) fail("DataArray '" + name + "': binary data shorter than its header says");
        bytes.resize(n);
      } else {
        std::string all = decode_base64(compact);
        const std::uint64_t n = header_word(all.data());
        if (all.size() < header_bytes_ + n) fail("DataArray '" + name + "': binary data shorter than its header says");
        bytes = all.substr(header_bytes_, n);
      }
    } else {
      std::string first = decode_base64(std::string_view(compact).substr(0, one));
      const std::uint64_t nb = header_word(first.data());
      const std::size_t hchars = ((3 + nb) * header_bytes_ + 2) / 3 * 4;
      if (compact.size() < hchars) fail("DataArray '" + name + "': compressed header truncated");
      std::string header = decode_base64(std::string_view(compact).substr(0, hchars));
      std::string blocks = decode_base64(std::string_view(compact).substr(hchars));
      bytes = inflate_blocks(header, blocks, name);
    }
  };
  if (format == "binary") {
    from_base64(array.text);
  } else if (format == "appended") {
    if (appended_begin_ == std::string::npos) fail("DataArray '" + name + "' is appended but there is no AppendedData");
    std::uint64_t offset = 0;
    const std::string o = array.attribute("offset", "0");
    auto r = std::from_chars(o.data(), o.data() + o.size(), offset);
    if (r.ec != std::errc()) fail("DataArray '" + name + "': bad offset '" + o + "'");
    if (appended_encoding_ == "base64") {
      if (appended_begin_ + offset > appended_end_) fail("DataArray '" + name + "': offset past the end of AppendedData");
      // The base64 text of one array ends where the next begins; decoding to the end is harmless
      // (the header says how many bytes are ours) but slow, so cut at the next array's offset.
      std::uint64_t next = appended_end_ - appended_begin_;
      for (const auto& a : arrays_) {
        std::uint64_t x = 0;
        const std::string s = a.attribute("offset", "");
        if (a.attribute("format") == "appended" && std::from_chars(s.data(), s.data() + s.size(), x).ec == std::errc() &&
            x > offset && x < next)
          next = x;
      }
      from_base64(std::string_view(data_).substr(appended_begin_ + offset, next - offset));
    } else if (appended_encoding_ == "raw") {
      const std::size_t at = appended_begin_ + offset;
      if (at + header_bytes_ > data_.size()) fail("DataArray '" + name + "': offset past the end of the file");
      if (!compressed_) {
        const std::uint64_t n = header_word(data_.data() + at);
        if (at + header_bytes_ + n > data_.size()) fail("DataArray '" + name + "': data runs past the end of the file (truncated?)");
        bytes = data_.substr(at + header_bytes_, n);
      } else {
        const std::uint64_t nb = header_word(data_.data() + at);
        const std::size_t hbytes = (3 + nb) * header_bytes_;
        if (at + hbytes > data_.size()) fail("DataArray '" + name + "': compressed header truncated");
        std::string header = data_.substr(at, hbytes);
        std::uint64_t total = 0;
        for (std::uint64_t b = 0; b < nb; ++b) total += header_word(header.data() + (3 + b) * header_bytes_);
        if (at + hbytes + total > data_.size()) fail("DataArray '" + name + "': compressed data truncated");
        bytes = inflate_blocks(header, std::string_view(data_).substr(at + hbytes, total), name);
      }
    } else {
      fail("AppendedData encoding '" + appended_encoding_ + "' not supported (raw or base64)");
    }
  } else {
    fail("DataArray '" + name + "': unknown format '" + format + "'");
  }
  return convert(bytes, type, name);
}

const char* vtk_type_name(std::int64_t t) {
  switch (t) {
    case 10: return "tetra";
    case 11: return "voxel";
    case 12: return "hexahedron";
    case 13: return "wedge";
    case 14: return "pyramid";
    case 15: return "pentagonal prism";
    case 16: return "hexagonal prism";
    case 24: return "quadratic tetra";
    case 25: return "quadratic hexahedron";
    case 26: return "quadratic wedge";
    case 27: return "quadratic pyramid";
    case 29: return "triquadratic hexahedron";
    case 42: return "polyhedron";
    default: return "non-hexahedral";
  }
}

bool vtk_lower_dimensional(std::int64_t t) {
  static const std::int64_t kLower[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 21, 22, 23, 28, 30, 34, 35, 36, 37, 68, 69, 70};
  return std::find(std::begin(kLower), std::end(kLower), t) != std::end(kLower);
}

HexMesh VtuReader::read(ReadHexMeshInfo* info) {
  parse_xml();
  if (root_.empty()) fail("not a VTK XML file (no <VTKFile> element)");
  if (root_.count("type") && root_["type"] != "UnstructuredGrid")
    fail("VTK XML type '" + root_["type"] + "' is not an UnstructuredGrid");
  const std::string header_type = root_.count("header_type") ? root_["header_type"] : "UInt32";
  if (header_type == "UInt32") header_bytes_ = 4;
  else if (header_type == "UInt64") header_bytes_ = 8;
  else fail("header_type '" + header_type + "' not supported (UInt32 or UInt64)");
  if (root_.count("compressor")) {
    const std::string c = root_["compressor"];
    if (c != "vtkZLibDataCompressor") fail("compressed VTU (" + c + ") not supported; only vtkZLibDataCompressor");
    compressed_ = true;
  }
  const std::uint16_t one = 1;
  unsigned char low;
  std::memcpy(&low, &one, 1);
  const bool little = low == 1;
  const std::string order = root_.count("byte_order") ? root_["byte_order"] : "LittleEndian";
  swap_ = (order == "BigEndian") == little;
  if (pieces_.empty()) fail("no <Piece> in the UnstructuredGrid");

  HexMesh mesh;
  std::vector<std::int64_t> physical;  // meshio's gmsh:physical, used when there is no component_id
  bool any_binary = false, any_appended = false;
  std::size_t skipped = 0;
  for (std::size_t pi = 0; pi < pieces_.size(); ++pi) {
    const VtuPiece& piece = pieces_[pi];
    const XmlElement *points = nullptr, *conn = nullptr, *offs = nullptr, *types = nullptr;
    std::map<std::string, const XmlElement*> cell_data;
    for (const auto& a : arrays_) {
      if (a.piece != pi) continue;
      if (a.attribute("format") == "binary") any_binary = true;
      if (a.attribute("format") == "appended") any_appended = true;
      if (a.parent == "Points") points = &a;
      else if (a.parent == "Cells") {
        const std::string n = a.attribute("Name");
        if (n == "connectivity") conn = &a;
        else if (n == "offsets") offs = &a;
        else if (n == "types") types = &a;
      } else if (a.parent == "CellData") {
        cell_data[a.attribute("Name")] = &a;
      }
    }
    const std::size_t base = mesh.nodes.size();
    if (piece.points > 0) {
      if (!points) fail("Piece " + std::to_string(pi) + " has no Points array");
      Values p = decode(*points);
      if (p.size() != 3 * piece.points)
        fail("Points has " + std::to_string(p.size()) + " values, expected 3 x " + std::to_string(piece.points));
      for (std::size_t k = 0; k < piece.points; ++k)
        mesh.nodes.push_back({p.as_double(3 * k), p.as_double(3 * k + 1), p.as_double(3 * k + 2)});
    }
    if (piece.cells == 0) continue;
    if (!conn || !offs || !types) fail("Piece " + std::to_string(pi) + " lacks Cells connectivity/offsets/types");
    Values c = decode(*conn), o = decode(*offs), t = decode(*types);
    if (o.size() != piece.cells || t.size() != piece.cells)
      fail("Cells offsets/types have " + std::to_string(o.size()) + "/" + std::to_string(t.size()) + " entries for " +
           std::to_string(piece.cells) + " cells");
    struct Ids { const char* name; std::vector<std::int32_t>* dst; };
    std::vector<std::pair<Values, std::vector<std::int64_t>*>> wanted;
    std::vector<std::int64_t> comp, cell, kind, phys;
    auto want = [&](const std::string& n, std::vector<std::int64_t>* dst) {
      auto it = cell_data.find(n);
      if (it == cell_data.end()) return;
      Values v = decode(*it->second);
      if (v.size() != piece.cells) fail("cell data '" + n + "' has " + std::to_string(v.size()) + " values for " + std::to_string(piece.cells) + " cells");
      dst->resize(v.size());
      for (std::size_t k = 0; k < v.size(); ++k) (*dst)[k] = v.as_int(k);
    };
    want("component_id", &comp);
    want("cell_id", &cell);
    want("kind_id", &kind);
    want("gmsh:physical", &phys);
    std::int64_t begin = 0;
    for (std::size_t k = 0; k < piece.cells; ++k) {
      const std::int64_t end = o.as_int(k);
      const std::int64_t type = t.as_int(k);
      if (end < begin || end > static_cast<std::int64_t>(c.size()))
        fail("cell " + std::to_string(k) + ": offsets are not increasing or run past the connectivity");
      if (type == 12 || type == 11) {
        if (end - begin != 8) fail("cell " + std::to_string(k) + ": hexahedron with " + std::to_string(end - begin) + " nodes");
        Hex h;
        for (int j = 0; j < 8; ++j) {
          const std::int64_t v = c.as_int(static_cast<std::size_t>(begin + j));
          if (v < 0 || static_cast<std::size_t>(v) >= piece.points)
            fail("cell " + std::to_string(k) + " references point " + std::to_string(v) + ", only " + std::to_string(piece.points) + " points");
          h[j] = static_cast<std::uint32_t>(base + static_cast<std::size_t>(v));
        }
        if (type == 11) {  // voxel: lexicographic corners -> hex order
          std::swap(h[2], h[3]);
          std::swap(h[6], h[7]);
        }
        mesh.hexes.push_back(h);
        if (!comp.empty()) mesh.component_ids.push_back(static_cast<std::int32_t>(comp[k]));
        if (!cell.empty()) mesh.cell_ids.push_back(static_cast<std::int32_t>(cell[k]));
        if (!kind.empty()) mesh.kind_ids.push_back(static_cast<std::int32_t>(kind[k]));
        if (comp.empty() && !phys.empty()) physical.push_back(phys[k]);
      } else if (vtk_lower_dimensional(type)) {
        ++skipped;
      } else {
        fail("cell " + std::to_string(k) + " is a " + vtk_type_name(type) + " (VTK type " + std::to_string(type) +
             "); only hexahedra (VTK type 12) are supported");
      }
      begin = end;
    }
  }
  auto drop_partial = [&](std::vector<std::int32_t>& ids) { if (ids.size() != mesh.hexes.size()) ids.clear(); };
  drop_partial(mesh.component_ids);
  drop_partial(mesh.cell_ids);
  drop_partial(mesh.kind_ids);
  if (mesh.component_ids.empty() && physical.size() == mesh.hexes.size() && !physical.empty()) {
    std::vector<std::int64_t> tags = physical;
    std::sort(tags.begin(), tags.end());
    tags.erase(std::unique(tags.begin(), tags.end()), tags.end());
    for (std::int64_t p : physical)
      mesh.component_ids.push_back(static_cast<std::int32_t>(std::lower_bound(tags.begin(), tags.end(), p) - tags.begin()));
    for (std::int64_t p : tags) mesh.component_names.push_back("physical_" + std::to_string(p));
  }
  for (std::int32_t id : mesh.component_ids) {
    if (id < 0) fail("negative component_id " + std::to_string(id));
  }
  if (!mesh.component_ids.empty() && mesh.component_names.empty()) {
    const std::int32_t n = *std::max_element(mesh.component_ids.begin(), mesh.component_ids.end()) + 1;
    if (names_.size() >= static_cast<std::size_t>(n)) mesh.component_names = names_;
    else for (std::int32_t k = 0; k < n; ++k) mesh.component_names.push_back("component_" + std::to_string(k));
  }
  if (info) {
    info->format = any_appended ? "vtu-appended" : any_binary ? "vtu-binary" : "vtu-ascii";
    info->skipped_lower_dimensional = skipped;
  }
  return mesh;
}

// ================================================================ MSH 4.1 ASCII

class MshReader {
 public:
  MshReader(const std::string& path, std::string data) : path_(path), data_(std::move(data)) {}
  HexMesh read(ReadHexMeshInfo* info);

 private:
  [[noreturn]] void fail(const std::string& what) const {
    const std::size_t line = 1 + static_cast<std::size_t>(std::count(data_.begin(), data_.begin() + std::min(pos_, data_.size()), '\n'));
    throw InputError(path_ + ":" + std::to_string(line) + ": " + what);
  }
  void skip_space() { while (pos_ < data_.size() && is_space(data_[pos_])) ++pos_; }
  std::string_view token() {
    skip_space();
    if (pos_ >= data_.size()) fail("unexpected end of file in $" + section_);
    std::size_t b = pos_;
    while (pos_ < data_.size() && !is_space(data_[pos_])) ++pos_;
    return std::string_view(data_).substr(b, pos_ - b);
  }
  std::int64_t integer() {
    std::string_view t = token();
    std::int64_t v = 0;
    auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size()) fail("'" + std::string(t) + "' is not an integer in $" + section_);
    return v;
  }
  double real() {
    std::string_view t = token();
    double v = 0;
    auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size()) {
      std::string s(t);
      char* e = nullptr;
      v = std::strtod(s.c_str(), &e);
      if (e == s.c_str() || *e) fail("'" + s + "' is not a number in $" + section_);
    }
    return v;
  }
  std::string quoted() {
    skip_space();
    if (pos_ >= data_.size() || data_[pos_] != '"') return std::string(token());
    std::size_t e = data_.find('"', pos_ + 1);
    if (e == std::string::npos) fail("unterminated string in $" + section_);
    std::string s = data_.substr(pos_ + 1, e - pos_ - 1);
    pos_ = e + 1;
    return s;
  }
  // Binary MSH 4.1 (little endian checked at $MeshFormat): int = 4 bytes, size_t = data size.
  template <class T>
  T binary_value() {
    if (pos_ + sizeof(T) > data_.size()) fail("binary data truncated in $" + section_);
    T v;
    std::memcpy(&v, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::int64_t binary_size() {
    if (size_bytes_ == 8) return static_cast<std::int64_t>(binary_value<std::uint64_t>());
    return static_cast<std::int64_t>(binary_value<std::uint32_t>());
  }
  /// A count (size_t in binary), a tag (int in binary), a coordinate (double in binary).
  std::int64_t count() { return binary_ ? binary_size() : integer(); }
  std::int64_t tag() { return binary_ ? binary_value<std::int32_t>() : integer(); }
  double number() { return binary_ ? binary_value<double>() : real(); }
  void skip_newline() {
    if (pos_ < data_.size() && data_[pos_] == '\r') ++pos_;
    if (pos_ < data_.size() && data_[pos_] == '\n') ++pos_;
  }
  void skip_bytes(std::size_t n) {
    if (pos_ + n > data_.size()) fail("binary data truncated in $" + section_);
    pos_ += n;
  }
  void skip_line() {
    std::size_t e = data_.find('\n', pos_);
    pos_ = e == std::string::npos ? data_.size() : e + 1;
  }
  void expect_end() {
    std::string_view t = token();
    if (t != "$End" + section_) fail("expected $End" + section_ + ", found '" + std::string(t) + "'");
  }
  void skip_section() {
    const std::string end = "$End" + section_;
    std::size_t e = data_.find(end, pos_);
    if (e == std::string::npos) fail("missing " + end);
    pos_ = e + end.size();
  }

  std::string path_, data_;
  std::size_t pos_ = 0;
  std::string section_;
  bool binary_ = false;
  std::size_t size_bytes_ = 8;
};

/// Nodes per element of the Gmsh types a hex mesh file may also hold (to skip them in binary).
int msh_nodes_per_element(std::int64_t type) {
  switch (type) {
    case 15: return 1;
    case 1: return 2;
    case 2: case 8: return 3;
    case 3: case 26: return 4;
    case 27: return 5;
    case 9: case 28: return 6;
    case 16: return 8;
    case 10: case 20: return 9;
    case 21: return 10;
    case 22: return 12;
    case 23: case 24: return 15;
    case 25: return 21;
    default: return -1;
  }
}

int msh_element_dimension(std::int64_t type) {
  switch (type) {
    case 15: return 0;
    case 1: case 8: case 26: case 27: case 28: return 1;
    case 2: case 3: case 9: case 10: case 16: case 20: case 21: case 22: case 23: case 24: case 25: return 2;
    default: return 3;
  }
}

const char* msh_type_name(std::int64_t type) {
  switch (type) {
    case 4: return "tetrahedron";
    case 5: return "hexahedron";
    case 6: return "prism";
    case 7: return "pyramid";
    case 11: return "10-node tetrahedron";
    case 12: return "27-node hexahedron";
    case 13: return "18-node prism";
    case 14: return "14-node pyramid";
    case 17: return "20-node hexahedron";
    case 18: return "15-node prism";
    case 19: return "13-node pyramid";
    default: return "non-hexahedral element";
  }
}

HexMesh MshReader::read(ReadHexMeshInfo* info) {
  std::map<std::int64_t, std::string> physical_names;  // dimension-3 groups
  std::map<std::int64_t, std::int64_t> volume_physical;  // volume entity -> first physical tag
  std::vector<std::pair<std::int64_t, Vec3>> nodes;      // (tag, position)
  struct Element { std::int64_t tag; Hex tags; std::int64_t entity; };
  std::vector<Element> elements;
  std::map<std::string, std::unordered_map<std::int64_t, std::int64_t>> element_data;
  std::size_t skipped = 0;
  bool format_seen = false;

  while (true) {
    skip_space();
    if (pos_ >= data_.size()) break;
    std::string_view head = token();
    if (head.empty() || head[0] != '$') fail("expected a $Section, found '" + std::string(head.substr(0, 40)) + "'");
    section_ = std::string(head.substr(1));
    if (binary_) skip_newline();  // binary data starts right after the header's line end
    if (section_ == "MeshFormat") {
      std::string version(token());
      const std::int64_t file_type = integer();
      const std::int64_t data_size = integer();
      if (version.rfind("4.1", 0) != 0)
        fail("MSH version " + version + " not supported (only 4.1; re-save with gmsh -format msh41)");
      if (file_type == 1) {
        if (data_size != 8 && data_size != 4) fail("binary MSH with size_t of " + std::to_string(data_size) + " bytes not supported");
        size_bytes_ = static_cast<std::size_t>(data_size);
        if (pos_ < data_.size() && data_[pos_] == '\r') ++pos_;
        if (pos_ < data_.size() && data_[pos_] == '\n') ++pos_;
        if (binary_value<std::int32_t>() != 1) fail("big-endian binary MSH not supported");
        binary_ = true;
      } else if (file_type != 0) {
        fail("MSH file type " + std::to_string(file_type) + " unknown (0 ASCII, 1 binary)");
      }
      format_seen = true;
      expect_end();
    } else if (!format_seen) {
      fail("file does not start with $MeshFormat (not a Gmsh mesh?)");
    } else if (section_ == "PhysicalNames") {
      const std::int64_t n = integer();
      for (std::int64_t k = 0; k < n; ++k) {
        const std::int64_t dim = integer(), tag = integer();
        std::string name = quoted();
        if (dim == 3) physical_names[tag] = name;
      }
      expect_end();
    } else if (section_ == "Entities") {
      std::int64_t counts[4];
      for (auto& c : counts) c = count();
      for (int d = 0; d < 4; ++d)
        for (std::int64_t k = 0; k < counts[d]; ++k) {
          const std::int64_t entity = tag();
          for (int j = 0; j < (d == 0 ? 3 : 6); ++j) number();
          const std::int64_t np = count();
          for (std::int64_t j = 0; j < np; ++j) {
            const std::int64_t p = tag();
            if (d == 3 && j == 0) volume_physical[entity] = p;
          }
          if (d > 0) {
            const std::int64_t nb = count();
            for (std::int64_t j = 0; j < nb; ++j) tag();
          }
        }
      expect_end();
    } else if (section_ == "Nodes") {
      const std::int64_t blocks = count(), total = count();
      count();
      count();
      if (total < 0 || static_cast<std::size_t>(total) > data_.size()) fail("bad node count " + std::to_string(total));
      nodes.reserve(static_cast<std::size_t>(total));
      for (std::int64_t b = 0; b < blocks; ++b) {
        const std::int64_t dim = tag();
        tag();
        const std::int64_t parametric = tag(), n = count();
        if (n < 0 || static_cast<std::size_t>(n) > data_.size()) fail("bad node block size " + std::to_string(n));
        const std::size_t first = nodes.size();
        for (std::int64_t k = 0; k < n; ++k) nodes.push_back({count(), {}});
        for (std::int64_t k = 0; k < n; ++k) {
          Vec3& p = nodes[first + static_cast<std::size_t>(k)].second;
          p.x = number();
          p.y = number();
          p.z = number();
          if (parametric) for (std::int64_t j = 0; j < dim; ++j) number();
        }
      }
      expect_end();
    } else if (section_ == "Elements") {
      const std::int64_t blocks = count(), total = count();
      count();
      count();
      if (total < 0 || static_cast<std::size_t>(total) > data_.size()) fail("bad element count " + std::to_string(total));
      elements.reserve(static_cast<std::size_t>(total));
      for (std::int64_t b = 0; b < blocks; ++b) {
        const std::int64_t dim = tag(), entity = tag(), type = tag(), n = count();
        if (n < 0 || static_cast<std::size_t>(n) > data_.size()) fail("bad element block size " + std::to_string(n));
        if (dim < 3 && msh_element_dimension(type) < 3) {
          if (binary_) {
            const int per = msh_nodes_per_element(type);
            if (per < 0) fail("element type " + std::to_string(type) + " unknown");
            skip_bytes(static_cast<std::size_t>(n) * (1 + per) * size_bytes_);
          } else {
            skip_line();
            for (std::int64_t k = 0; k < n; ++k) skip_line();
          }
          skipped += static_cast<std::size_t>(n);
          continue;
        }
        for (std::int64_t k = 0; k < n; ++k) {
          Element e;
          e.tag = count();
          if (type != 5)
            fail("element " + std::to_string(e.tag) + " is a " + msh_type_name(type) + " (Gmsh type " + std::to_string(type) +
                 "); only hexahedra (type 5) are supported");
          e.entity = entity;
          for (int j = 0; j < 8; ++j) {
            const std::int64_t t = count();
            if (t < 0 || t > UINT32_MAX) fail("element " + std::to_string(e.tag) + ": bad node tag " + std::to_string(t));
            e.tags[j] = static_cast<std::uint32_t>(t);
          }
          elements.push_back(e);
        }
      }
      expect_end();
    } else if (section_ == "ElementData") {
      const std::int64_t ns = integer();
      std::string name;
      for (std::int64_t k = 0; k < ns; ++k) { std::string s = quoted(); if (k == 0) name = s; }
      const std::int64_t nr = integer();
      for (std::int64_t k = 0; k < nr; ++k) real();
      const std::int64_t ni = integer();
      std::int64_t components = 1, values = 0;
      for (std::int64_t k = 0; k < ni; ++k) {
        const std::int64_t v = integer();
        if (k == 1) components = v;
        if (k == 2) values = v;
      }
      if ((name == "cell_id" || name == "kind_id" || name == "component_id") && components == 1) {
        auto& dst = element_data[name];
        if (binary_) skip_newline();
        for (std::int64_t k = 0; k < values; ++k) {
          const std::int64_t element = binary_ ? binary_value<std::int32_t>() : integer();
          dst[element] = static_cast<std::int64_t>(std::llround(number()));
        }
        expect_end();
      } else {
        skip_section();
      }
    } else {
      skip_section();
    }
  }
  if (!format_seen) fail("empty file (no $MeshFormat)");

  // Nodes: ordered by tag (a symhex file has tag = index + 1, so the order round-trips).
  std::sort(nodes.begin(), nodes.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::unordered_map<std::int64_t, std::uint32_t> index_of;
  const bool dense = !nodes.empty() && nodes.back().first - nodes.front().first + 1 == static_cast<std::int64_t>(nodes.size());
  if (!dense) {
    index_of.reserve(nodes.size());
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      if (k > 0 && nodes[k].first == nodes[k - 1].first) {
        pos_ = 0;
        throw InputError(path_ + ": node tag " + std::to_string(nodes[k].first) + " defined twice");
      }
      index_of[nodes[k].first] = static_cast<std::uint32_t>(k);
    }
  }
  HexMesh mesh;
  mesh.nodes.reserve(nodes.size());
  for (const auto& n : nodes) mesh.nodes.push_back(n.second);

  std::sort(elements.begin(), elements.end(), [](const Element& a, const Element& b) { return a.tag < b.tag; });
  mesh.hexes.reserve(elements.size());
  for (const Element& e : elements) {
    Hex h;
    for (int j = 0; j < 8; ++j) {
      const std::int64_t t = e.tags[j];
      if (dense) {
        const std::int64_t k = t - nodes.front().first;
        if (k < 0 || k >= static_cast<std::int64_t>(nodes.size()))
          throw InputError(path_ + ": element " + std::to_string(e.tag) + " references undefined node " + std::to_string(t));
        h[j] = static_cast<std::uint32_t>(k);
      } else {
        auto it = index_of.find(t);
        if (it == index_of.end())
          throw InputError(path_ + ": element " + std::to_string(e.tag) + " references undefined node " + std::to_string(t));
        h[j] = it->second;
      }
    }
    mesh.hexes.push_back(h);
  }

  // Components: the dimension-3 physical groups (all named ones, in tag order, so empty groups
  // keep their index), else the volume entities when there are several.
  std::vector<std::int64_t> groups;
  for (const auto& [tag, name] : physical_names) groups.push_back(tag);
  bool any_physical = false;
  for (const Element& e : elements)
    if (auto it = volume_physical.find(e.entity); it != volume_physical.end()) {
      any_physical = true;
      if (!physical_names.count(it->second)) groups.push_back(it->second);
    }
  std::sort(groups.begin(), groups.end());
  groups.erase(std::unique(groups.begin(), groups.end()), groups.end());
  auto comp_data = element_data.find("component_id");
  if (comp_data != element_data.end()) {
    for (const Element& e : elements) {
      auto it = comp_data->second.find(e.tag);
      if (it == comp_data->second.end()) { mesh.component_ids.clear(); break; }
      mesh.component_ids.push_back(static_cast<std::int32_t>(it->second));
    }
  }
  if (mesh.component_ids.empty() && any_physical) {
    for (const Element& e : elements) {
      auto it = volume_physical.find(e.entity);
      const std::int64_t p = it == volume_physical.end() ? -1 : it->second;
      auto g = std::lower_bound(groups.begin(), groups.end(), p);
      if (p < 0 || g == groups.end() || *g != p)
        throw InputError(path_ + ": element " + std::to_string(e.tag) + " lies in volume " + std::to_string(e.entity) +
                         " without a physical group while others have one");
      mesh.component_ids.push_back(static_cast<std::int32_t>(g - groups.begin()));
    }
    for (std::int64_t g : groups)
      mesh.component_names.push_back(physical_names.count(g) ? physical_names[g] : "physical_" + std::to_string(g));
  } else if (mesh.component_ids.empty()) {
    std::vector<std::int64_t> entities;
    for (const Element& e : elements) entities.push_back(e.entity);
    std::sort(entities.begin(), entities.end());
    entities.erase(std::unique(entities.begin(), entities.end()), entities.end());
    if (entities.size() > 1) {
      for (const Element& e : elements)
        mesh.component_ids.push_back(static_cast<std::int32_t>(std::lower_bound(entities.begin(), entities.end(), e.entity) - entities.begin()));
      for (std::int64_t v : entities) mesh.component_names.push_back("volume_" + std::to_string(v));
    }
  }
  if (!mesh.component_ids.empty() && mesh.component_names.empty()) {
    const std::int32_t n = *std::max_element(mesh.component_ids.begin(), mesh.component_ids.end()) + 1;
    for (std::int32_t k = 0; k < n; ++k) mesh.component_names.push_back("component_" + std::to_string(k));
  }
  auto take = [&](const char* name, std::vector<std::int32_t>& dst) {
    auto it = element_data.find(name);
    if (it == element_data.end()) return;
    for (const Element& e : elements) {
      auto v = it->second.find(e.tag);
      if (v == it->second.end()) { dst.clear(); return; }
      dst.push_back(static_cast<std::int32_t>(v->second));
    }
  };
  take("cell_id", mesh.cell_ids);
  take("kind_id", mesh.kind_ids);
  if (info) {
    info->format = binary_ ? "msh-4.1-binary" : "msh-4.1-ascii";
    info->skipped_lower_dimensional = skipped;
  }
  return mesh;
}

}  // namespace

HexMesh read_hex_mesh(const std::string& path, ReadHexMeshInfo* info) {
  const std::string ext = lower_extension(path);
  if (ext != ".vtu" && ext != ".msh")
    throw InputError(path + ": unknown hex mesh format '" + ext + "' (expected .vtu or .msh)");
  std::string data = read_whole_file(path);
  if (data.empty()) throw InputError(path + ": empty file");
  if (ext == ".vtu") return VtuReader(path, std::move(data)).read(info);
  return MshReader(path, std::move(data)).read(info);
}

}  // namespace symhex
