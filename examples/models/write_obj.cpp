#include <charconv>
#include <fstream>
#include <stdexcept>

#include "models/models.h"

namespace symhex::models {

namespace {
void append_number(std::string& out, double x) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);  // shortest round-trip form
  out.append(buf, res.ptr);
}
void append_index(std::string& out, std::size_t i) {
  char buf[24];
  const auto res = std::to_chars(buf, buf + sizeof buf, i);
  out.append(buf, res.ptr);
}
}  // namespace

std::string format_obj(const std::vector<Component>& components) {
  std::string out;
  std::size_t base = 1;
  for (const Component& c : components) {
    out += "o " + c.name + "\n";
    for (const Vec3& v : c.mesh.vertices) {
      out += "v ";
      append_number(out, v.x);
      out += ' ';
      append_number(out, v.y);
      out += ' ';
      append_number(out, v.z);
      out += '\n';
    }
    for (const auto& t : c.mesh.triangles) {
      out += "f ";
      append_index(out, t[0] + base);
      out += ' ';
      append_index(out, t[1] + base);
      out += ' ';
      append_index(out, t[2] + base);
      out += '\n';
    }
    base += c.mesh.vertices.size();
  }
  return out;
}

void write_obj(const std::string& path, const std::vector<Component>& components) {
  const std::string text = format_obj(components);
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + path);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace symhex::models
