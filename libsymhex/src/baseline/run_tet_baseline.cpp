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
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>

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

// TetGen's output, copied out of the child process.
struct TetgenOutput {
  std::vector<double> points;  ///< x, y, z per point
  std::vector<int> tets;       ///< four 0-based corners per tet
  double seconds = 0;          ///< tetrahedralize() only
};

// Message header sent by the child through the pipe.
struct ChildHeader {
  int status = 0;  // 0 ok, 1 TetGen threw `code`, 2 out of memory, 3 not linear tets
  int code = 0;
  std::int64_t points = 0;
  std::int64_t tets = 0;
  double seconds = 0;
};

bool write_all(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

std::string read_file_tail(std::FILE* f, std::size_t limit = 4000) {
  if (!f) return {};
  std::fflush(f);
  std::fseek(f, 0, SEEK_END);
  const long size = std::ftell(f);
  const long start = std::max(0L, size - static_cast<long>(limit));
  std::fseek(f, start, SEEK_SET);
  std::string text(static_cast<std::size_t>(std::max(0L, size - start)), '\0');
  text.resize(std::fread(text.data(), 1, text.size(), f));
  return text;
}

// Runs tetrahedralize() in a forked child: TetGen 1.5.0 aborts on some internal assertions
// (refineregion, "Assertion `0' failed"), which no catch can stop; in a child it becomes a
// GeometryError. The child's stdout and stderr (TetGen's chatter) go to a temporary file
// that is read only on failure, so nothing reaches our stdout.
TetgenOutput run_tetgen_isolated(const TriangleMesh& mesh, tetgenbehavior& behavior,
                                 const std::string& where, double size) {
  std::FILE* log = std::tmpfile();
  int fds[2];
  if (!log || ::pipe(fds) != 0) {
    if (log) std::fclose(log);
    throw InternalError("cannot create a pipe or temporary file for TetGen");
  }
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    std::fclose(log);
    throw InternalError("cannot fork for TetGen: " + std::string(std::strerror(errno)));
  }
  if (pid == 0) {  // child: mesh, send, _exit (no destructors, no atexit of the parent)
    ::close(fds[0]);
    ::dup2(::fileno(log), STDOUT_FILENO);
    ::dup2(::fileno(log), STDERR_FILENO);
    ChildHeader h;
    try {
      tetgenio in, out;
      fill_tetgen_input(mesh, in);
      const auto t0 = std::chrono::steady_clock::now();
      tetrahedralize(&behavior, &in, &out);
      h.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (out.numberofcorners != 4) {
        h.status = 3;
        h.code = out.numberofcorners;
        write_all(fds[1], &h, sizeof h);
      } else {
        h.points = out.numberofpoints;
        h.tets = out.numberoftetrahedra;
        std::vector<int> tets(out.tetrahedronlist, out.tetrahedronlist + 4 * h.tets);
        for (int& v : tets) v -= out.firstnumber;
        write_all(fds[1], &h, sizeof h);
        write_all(fds[1], out.pointlist, sizeof(double) * 3 * static_cast<std::size_t>(h.points));
        write_all(fds[1], tets.data(), sizeof(int) * tets.size());
      }
    } catch (int code) {
      h.status = 1;
      h.code = code;
      write_all(fds[1], &h, sizeof h);
    } catch (const std::bad_alloc&) {
      h.status = 2;
      write_all(fds[1], &h, sizeof h);
    }
    std::fflush(stdout);
    ::_exit(0);
  }
  ::close(fds[1]);
  std::vector<char> data;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    data.insert(data.end(), buffer, buffer + n);
  }
  ::close(fds[0]);
  int wstatus = 0;
  while (::waitpid(pid, &wstatus, 0) < 0 && errno == EINTR) {
  }
  const std::string said = summarize_tetgen_output(read_file_tail(log));
  std::fclose(log);
  const std::string detail = said.empty() ? "" : ": " + said;

  if (WIFSIGNALED(wstatus))
    throw GeometryError("TetGen crashed on " + where + " (signal " + std::to_string(WTERMSIG(wstatus)) + ", " +
                        strsignal(WTERMSIG(wstatus)) + ")" + detail);
  ChildHeader h;
  if (data.size() < sizeof h)
    throw GeometryError("TetGen stopped without a result on " + where + detail);
  std::memcpy(&h, data.data(), sizeof h);
  if (h.status == 1)
    throw GeometryError("TetGen failed on " + where + ": " + describe_tetgen_code(h.code) + " (TetGen code " +
                        std::to_string(h.code) + ")" + detail);
  if (h.status == 2)
    throw GeometryError("TetGen ran out of memory on " + where + " at size " + std::to_string(size));
  if (h.status == 3)
    throw InternalError("TetGen returned " + std::to_string(h.code) + "-node tets");
  const std::size_t expect = sizeof h + sizeof(double) * 3 * static_cast<std::size_t>(h.points) +
                             sizeof(int) * 4 * static_cast<std::size_t>(h.tets);
  if (data.size() != expect)
    throw InternalError("TetGen's result on " + where + " arrived truncated");
  TetgenOutput out;
  out.seconds = h.seconds;
  out.points.resize(3 * static_cast<std::size_t>(h.points));
  out.tets.resize(4 * static_cast<std::size_t>(h.tets));
  std::memcpy(out.points.data(), data.data() + sizeof h, sizeof(double) * out.points.size());
  std::memcpy(out.tets.data(), data.data() + sizeof h + sizeof(double) * out.points.size(),
              sizeof(int) * out.tets.size());
  return out;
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
    for (std::size_t v = 0; v < component.mesh.vertices.size(); ++v)
      if (!is_finite(component.mesh.vertices[v]))
        throw InputError(where + ": vertex " + std::to_string(v) + " has a non-finite coordinate");
    for (std::size_t t = 0; t < component.mesh.triangles.size(); ++t)
      for (std::uint32_t v : component.mesh.triangles[t])
        if (v >= component.mesh.vertices.size())
          throw InputError(where + ": triangle " + std::to_string(t) + " references vertex " + std::to_string(v) +
                           ", only " + std::to_string(component.mesh.vertices.size()) + " defined");

    tetgenbehavior behavior;
    std::vector<char> switches(result.switches.begin(), result.switches.end());
    switches.push_back('\0');
    if (!behavior.parse_commandline(switches.data()))
      throw InternalError("TetGen rejected the switches '" + result.switches + "'");
    behavior.maxvolume = max_volume;  // exact, whatever the printed digits

    const TetgenOutput out = run_tetgen_isolated(component.mesh, behavior, where, result.size);

    BaselineComponentResult cr;
    cr.name = component.name;
    cr.seconds = out.seconds;
    cr.input_volume = component.mesh.volume();
    cr.tetrahedra = out.tets.size() / 4;

    // Nodes actually used (TetGen may keep unused input points), renumbered in order.
    const std::size_t n_points = out.points.size() / 3;
    std::vector<std::uint32_t> local(n_points, UINT32_MAX);
    std::vector<std::uint32_t> used;
    used.reserve(n_points);
    const int* tl = out.tets.data();
    const int first_number = 0;
    for (std::size_t i = 0; i < 4 * cr.tetrahedra; ++i) {
      const int v = tl[i];
      if (v < 0 || static_cast<std::size_t>(v) >= n_points)
        throw InternalError("TetGen returned a tet corner out of range on " + where);
      if (local[v] == UINT32_MAX) {
        local[v] = static_cast<std::uint32_t>(used.size());
        used.push_back(static_cast<std::uint32_t>(v));
      }
    }
    cr.nodes = used.size();
    auto point = [&](std::uint32_t v) {
      return Vec3{out.points[3 * v], out.points[3 * v + 1], out.points[3 * v + 2]};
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
      for (int k = 0; k < 4; ++k) c[k] = local[tl[4 * t + k] - first_number];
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
