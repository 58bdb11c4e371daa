#include "symhex/io/read_assembly.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>

#include "io/read_support.h"

namespace symhex {

namespace {

std::string read_whole_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) detail::throw_read_error(path, 0, "is a folder, not a mesh file");
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) detail::throw_read_error(path, 0, std::string("cannot open: ") + std::strerror(errno));
  std::string data;
  std::fseek(f, 0, SEEK_END);
  long size = std::ftell(f);
  std::fseek(f, 0, SEEK_SET);
  if (size > 0) {
    data.resize(static_cast<std::size_t>(size));
    std::size_t got = std::fread(data.data(), 1, data.size(), f);
    data.resize(got);
  }
  std::fclose(f);
  return data;
}

std::string lower(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
}

}  // namespace

std::vector<Component> read_mesh_file(const std::string& path, const ReadOptions& options) {
  const std::filesystem::path p(path);
  const std::string ext = lower(p.extension().string());
  const std::string stem = p.stem().string();
  if (ext != ".obj" && ext != ".off" && ext != ".stl")
    detail::throw_read_error(path, 0,
                             "unknown extension '" + p.extension().string() + "' (expected .obj, .off or .stl)");
  const std::string data = read_whole_file(path);
  bool blank = true;
  for (char c : data)
    if (!(detail::is_blank(c) || c == '\n')) {
      blank = false;
      break;
    }
  if (blank) detail::throw_read_error(path, 0, data.empty() ? "empty file" : "file holds only white space");
  if (ext == ".obj") return read_obj(data, path, stem, options);
  if (ext == ".off") return read_off(data, path, stem, options);
  return read_stl(data, path, stem, options);
}

Assembly read_assembly(const std::vector<std::string>& paths, const ReadOptions& options) {
  Assembly a;
  for (const std::string& path : paths) {
    std::vector<Component> cs = read_mesh_file(path, options);
    for (Component& c : cs) a.components.push_back(std::move(c));
  }
  // Unique names: the first keeps its name, later ones get _2, _3, ...
  std::set<std::string> taken;
  for (const Component& c : a.components) taken.insert(c.name);
  std::set<std::string> seen;
  for (Component& c : a.components) {
    if (seen.insert(c.name).second) continue;
    for (int k = 2;; ++k) {
      std::string candidate = c.name + "_" + std::to_string(k);
      if (!taken.count(candidate)) {
        c.name = candidate;
        taken.insert(candidate);
        seen.insert(candidate);
        break;
      }
    }
  }
  return a;
}

}  // namespace symhex
