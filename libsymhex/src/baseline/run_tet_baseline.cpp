// The TetGen baseline. This is the only translation unit that includes tetgen.h.
#include "symhex/baseline/run_tet_baseline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <new>
#include <string>
#include <utility>
#include <vector>

#include "symhex/core/error.h"

#ifdef SYMHEX_WITH_TETGEN
#include <fcntl.h>
#include <unistd.h>

#include <tetgen.h>
#endif

namespace symhex {
namespace detail {
bool link_tetgen_terminate_fix();  // terminate_tetgen.cpp
}  // namespace detail

double tet_volume(const TetMesh& mesh, std::size_t t) {
  const Tet& k = mesh.tets[t];
  const Vec3& p0 = mesh.nodes[k[0]];
  return dot(cross(mesh.nodes[k[1]] - p0, mesh.nodes[k[2]] - p0), mesh.nodes[k[3]] - p0) / 6.0;
}

bool tet_baseline_available() {
#ifdef SYMHEX_WITH_TETGEN
  return true;
#else
  return false;
#endif
}

double default_baseline_size(const Assembly& assembly, const BaselineOptions& options) {
  const double diagonal = assembly.bbox().diagonal();
  if (assembly.components.empty() || !(diagonal > 0))
    throw InputError("the assembly is empty (no component with a non-degenerate box)");
  if (!(options.default_size_divisor > 0) || !std::isfinite(options.default_size_divisor))
    throw UsageError("default_size_divisor must be a positive number");
  return diagonal / options.default_size_divisor;
}

std::string make_tetgen_switches(const BaselineOptions& options, double size_abs) {
  if (!std::isfinite(size_abs) || !(size_abs > 0))
    throw UsageError("size " + std::to_string(size_abs) + " is not a positive number");
  if (!std::isfinite(options.radius_edge_ratio) || !(options.radius_edge_ratio > 0))
    throw UsageError("radius-edge ratio must be a positive number");
  // Volume of a regular tetrahedron of edge H.
  const double max_volume = size_abs * size_abs * size_abs / (6.0 * std::sqrt(2.0));
  char buffer[128];
  // %.9e: TetGen reads the number with strtod over [0-9.e+-], so an exponent is fine and
  // tiny or huge models keep nine significant digits.
  std::snprintf(buffer, sizeof buffer, "pq%.6ga%.9eQ%s", options.radius_edge_ratio, max_volume,
                options.keep_boundary ? "Y" : "");
  return buffer;
}

#ifdef SYMHEX_WITH_TETGEN
namespace {

const char* describe_tetgen_code(int code) {
  switch (code) {
    case 1: return "out of memory";
    case 2: return "internal error";
    case 3: return "a self-intersection was detected in the input";
    case 4: return "a very small input feature size was detected";
    case 5: return "two very close input facets were detected";
    case 10: return "input error";
    default: return "unknown error";
  }
}

// TetGen prints its diagnostics (which facets intersect, ...) with printf even under Q.
// They belong in the error message, not on our stdout: redirect fd 1 into a temporary
// file for the duration of one call and keep the text.
class StdoutCapture {
 public:
  StdoutCapture() {
    std::fflush(stdout);
    std::FILE* f = std::tmpfile();
    if (!f) return;
    file_ = f;
    saved_ = ::dup(STDOUT_FILENO);
    if (saved_ < 0 || ::dup2(::fileno(file_), STDOUT_FILENO) < 0) {
      if (saved_ >= 0) ::close(saved_);
      saved_ = -1;
    }
  }
  ~StdoutCapture() { restore(); if (file_) std::fclose(file_); }
  StdoutCapture(const StdoutCapture&) = delete;
  StdoutCapture& operator=(const StdoutCapture&) = delete;

  /// Restores stdout and returns what was printed (at most `limit` bytes, the last ones).
  std::string finish(std::size_t limit = 2000) {
    restore();
    if (!file_) return {};
    std::fseek(file_, 0, SEEK_END);
    long size = std::ftell(file_);
    long start = std::max(0L, size - static_cast<long>(limit));
    std::fseek(file_, start, SEEK_SET);
    std::string text(static_cast<std::size_t>(size - start), '\0');
    std::size_t got = std::fread(text.data(), 1, text.size(), file_);
    text.resize(got);
    return text;
  }

 private:
  void restore() {
    if (saved_ < 0) return;
    std::fflush(stdout);
    ::dup2(saved_, STDOUT_FILENO);
    ::close(saved_);
    saved_ = -1;
  }
  std::FILE* file_ = nullptr;
  int saved_ = -1;
};

// One line out of TetGen's chatter: the lines that say what is wrong, joined with "; ".
std::string summarize_tetgen_output(const std::string& text) {
  std::string summary;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    line = line.substr(first);
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (line.rfind("Hint", 0) == 0 || line.rfind("Please report", 0) == 0 ||
        line.rfind("the message above", 0) == 0 || line.rfind("command line you used", 0) == 0)
      continue;
    if (!summary.empty()) summary += "; ";
    summary += line;
    if (summary.size() > 400) { summary += " ..."; break; }
  }
  return summary;
}

void fill_tetgen_input(const TriangleMesh& mesh, tetgenio& in) {
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(mesh.vertices.size());
  in.pointlist = new REAL[3 * mesh.vertices.size()];
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    for (int c = 0; c < 3; ++c) in.pointlist[3 * i + c] = mesh.vertices[i][c];
  in.numberoffacets = static_cast<int>(mesh.triangles.size());
  in.facetlist = new tetgenio::facet[mesh.triangles.size()];
  in.facetmarkerlist = nullptr;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    tetgenio::facet& f = in.facetlist[t];
    f.numberofpolygons = 1;
    f.polygonlist = new tetgenio::polygon[1];
    f.numberofholes = 0;
    f.holelist = nullptr;
    tetgenio::polygon& p = f.polygonlist[0];
    p.numberofvertices = 3;
    p.vertexlist = new int[3];
    for (int c = 0; c < 3; ++c) p.vertexlist[c] = static_cast<int>(mesh.triangles[t][c]);
  }
}

}  // namespace
#endif

BaselineResult run_tet_baseline(const Assembly& assembly, const BaselineOptions& options) {
#ifndef SYMHEX_WITH_TETGEN
  (void)assembly;
  (void)options;
  throw UsageError("symhex was built without TetGen (configure with -DSYMHEX_WITH_TETGEN=ON)");
#else
  // TetGen's own terminatetetgen() double-frees; terminate_tetgen.cpp replaces it.
  if (!detail::link_tetgen_terminate_fix())
    throw InternalError("the TetGen error-path fix is not linked");
  BaselineResult result;
  // 0 means "the default"; anything else non-positive or NaN is rejected by make_tetgen_switches.
  result.size = options.size_abs == 0 ? default_baseline_size(assembly, options) : options.size_abs;
  result.switches = make_tetgen_switches(options, result.size);  // validates the size
  const double max_volume = result.size * result.size * result.size / (6.0 * std::sqrt(2.0));
  if (assembly.components.empty()) throw InputError("the assembly has no component");

  double edge_length_sum = 0;
  for (std::size_t ci = 0; ci < assembly.components.size(); ++ci) {
    const Component& component = assembly.components[ci];
    const std::string where = "component '" + component.name + "'" +
                              (component.source.empty() ? "" : " (" + component.source + ")");
    if (component.mesh.triangles.empty() || component.mesh.vertices.size() < 4)
      throw InputError(where + " has no closed surface to mesh");

    tetgenio in, out;
    fill_tetgen_input(component.mesh, in);
    tetgenbehavior behavior;
    std::vector<char> switches(result.switches.begin(), result.switches.end());
    switches.push_back('\0');
    if (!behavior.parse_commandline(switches.data()))
      throw InternalError("TetGen rejected the switches '" + result.switches + "'");
    behavior.maxvolume = max_volume;  // exact, whatever the printed digits

    const auto t0 = std::chrono::steady_clock::now();
    {
      StdoutCapture capture;
      try {
        tetrahedralize(&behavior, &in, &out);
      } catch (int code) {
        std::string said = summarize_tetgen_output(capture.finish());
        throw GeometryError("TetGen failed on " + where + ": " + describe_tetgen_code(code) +
                            " (TetGen code " + std::to_string(code) + ")" +
                            (said.empty() ? "" : ": " + said));
      } catch (const std::bad_alloc&) {
        throw GeometryError("TetGen ran out of memory on " + where + " at size " +
                            std::to_string(result.size));
      }
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (out.numberofcorners != 4)
      throw InternalError("TetGen returned " + std::to_string(out.numberofcorners) + "-node tets");

    BaselineComponentResult cr;
    cr.name = component.name;
    cr.seconds = seconds;
    cr.input_volume = component.mesh.volume();
    cr.tetrahedra = static_cast<std::size_t>(out.numberoftetrahedra);

    // Nodes actually used (TetGen may keep unused input points), renumbered in order.
    const std::size_t n_points = static_cast<std::size_t>(out.numberofpoints);
    std::vector<std::uint32_t> local(n_points, UINT32_MAX);
    std::vector<std::uint32_t> used;
    used.reserve(n_points);
    const int* tl = out.tetrahedronlist;
    for (std::size_t i = 0; i < 4 * cr.tetrahedra; ++i) {
      const int v = tl[i] - out.firstnumber;
      if (v < 0 || static_cast<std::size_t>(v) >= n_points)
        throw InternalError("TetGen returned a tet corner out of range on " + where);
      if (local[v] == UINT32_MAX) {
        local[v] = static_cast<std::uint32_t>(used.size());
        used.push_back(static_cast<std::uint32_t>(v));
      }
    }
    cr.nodes = used.size();
    auto point = [&](std::uint32_t v) {
      return Vec3{out.pointlist[3 * v], out.pointlist[3 * v + 1], out.pointlist[3 * v + 2]};
    };

    // Unique edges: six per tet, each as a sorted (lo, hi) pair of used-node indices.
    std::vector<std::uint64_t> edges;
    edges.reserve(6 * cr.tetrahedra);
    static constexpr int kTetEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    double volume = 0;
    TetMesh& kept = result.mesh;
    const auto base = static_cast<std::uint32_t>(kept.nodes.size());
    if (options.keep_tetrahedra) {
      kept.component_names.push_back(component.name);
      kept.nodes.reserve(kept.nodes.size() + used.size());
      for (std::uint32_t v : used) kept.nodes.push_back(point(v));
      kept.tets.reserve(kept.tets.size() + cr.tetrahedra);
      kept.component_ids.reserve(kept.component_ids.size() + cr.tetrahedra);
    }
    for (std::size_t t = 0; t < cr.tetrahedra; ++t) {
      std::uint32_t c[4];
      for (int k = 0; k < 4; ++k) c[k] = local[tl[4 * t + k] - out.firstnumber];
      for (const auto& e : kTetEdges) {
        std::uint64_t a = c[e[0]], b = c[e[1]];
        if (a > b) std::swap(a, b);
        edges.push_back(a << 32 | b);
      }
      const Vec3 p0 = point(used[c[0]]);
      double v = dot(cross(point(used[c[1]]) - p0, point(used[c[2]]) - p0), point(used[c[3]]) - p0) / 6.0;
      if (v < 0) {  // TetGen's own convention is the mirror of VTK's: store positive tets
        std::swap(c[1], c[2]);
        v = -v;
      }
      volume += v;
      if (options.keep_tetrahedra) {
        kept.tets.push_back({base + c[0], base + c[1], base + c[2], base + c[3]});
        kept.component_ids.push_back(static_cast<std::int32_t>(ci));
      }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    double length_sum = 0;
    for (std::uint64_t e : edges)
      length_sum += distance(point(used[e >> 32]), point(used[e & 0xffffffffu]));
    cr.edges = edges.size();
    cr.mean_edge_length = edges.empty() ? 0.0 : length_sum / static_cast<double>(edges.size());
    cr.volume = volume;

    result.tetrahedra += cr.tetrahedra;
    result.nodes += cr.nodes;
    result.edges += cr.edges;
    result.volume += cr.volume;
    result.input_volume += cr.input_volume;
    result.seconds += cr.seconds;
    edge_length_sum += length_sum;
    result.components.push_back(std::move(cr));
    if (options.progress)
      options.progress(ci, static_cast<double>(ci + 1) / static_cast<double>(assembly.components.size()));
  }
  result.mean_edge_length = result.edges ? edge_length_sum / static_cast<double>(result.edges) : 0.0;
  return result;
#endif
}

}  // namespace symhex
