#pragma once
// The `symhex` command's shared plumbing: subcommand registry, argument parsing, the
// output folder (written all-or-nothing) and report.json. Each subcommand lives in its own
// cmd_<name>.cpp: parse -> options struct -> library calls -> report.
#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "symhex/core/axis.h"
#include "symhex/core/error.h"

namespace symhex::cli {

using Json = nlohmann::ordered_json;

/// Parsed command line of one subcommand.
struct Args {
  std::vector<std::string> positional;
  std::map<std::string, std::string> values;  ///< --name VALUE or --name=VALUE
  std::set<std::string> flags;                ///< --name

  bool has(const std::string& name) const { return values.count(name) || flags.count(name); }
  std::string value(const std::string& name, const std::string& fallback = "") const {
    auto it = values.find(name);
    return it == values.end() ? fallback : it->second;
  }
  /// A finite positive number, or UsageError naming the option.
  double positive_number(const std::string& name, double fallback) const;
  int positive_integer(const std::string& name, int fallback) const;
};

/// What options a subcommand accepts; anything else is a UsageError.
struct ArgSpec {
  std::set<std::string> with_value;  ///< e.g. "out", "axis", "size"
  std::set<std::string> flags;       ///< e.g. "repair", "quiet"
  int min_positional = 0;
};

Args parse_args(const std::vector<std::string>& argv, const ArgSpec& spec, const std::string& command);

/// Axis from --axis (PX,PY,PZ,DX,DY,DZ) or nullopt-equivalent for `auto`/absent.
bool axis_given(const Args& args);
Axis axis_from_args(const Args& args);
/// report.json `axis`: {point: [x,y,z], direction: [x,y,z]}.
Json axis_json(const Axis& axis);

/// The output folder. Files are written under temporary names and renamed into place by
/// commit(); a run that fails before commit() leaves nothing behind. Refuses any path
/// that is one of the inputs (no command overwrites an input).
class OutputDir {
 public:
  OutputDir(const std::string& dir, const std::vector<std::string>& inputs);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  /// A temporary path to write `name` to; it becomes DIR/name at commit().
  std::string path_for(const std::string& name);
  void write_json(const std::string& name, const Json& json);
  void write_text(const std::string& name, const std::string& text);
  void commit();
  const std::filesystem::path& dir() const { return dir_; }
  /// Final names written so far (for report `files`).
  std::vector<std::string> final_paths() const;

 private:
  std::filesystem::path dir_;
  std::vector<std::filesystem::path> inputs_;
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> pending_;  // temp, final
  bool created_dir_ = false;
  bool committed_ = false;
};

/// Stage timings recorded by the subcommands (report `timings`).
class Timings {
 public:
  void start(const std::string& stage);
  void stop();
  Json to_json() const;
  template <class F>
  auto measure(const std::string& stage, F&& f) {
    start(stage);
    if constexpr (std::is_void_v<decltype(f())>) { f(); stop(); }
    else { auto r = f(); stop(); return r; }
  }

 private:
  std::vector<std::pair<std::string, double>> done_;
  std::string current_;
  std::chrono::steady_clock::time_point t0_;
};

/// Progress on stderr (stage and percent), silenced by --quiet, only after a second has passed.
class Progress {
 public:
  explicit Progress(bool quiet);
  ~Progress();
  void operator()(const std::string& stage, double fraction);

 private:
  bool quiet_;
  bool printed_ = false;
  std::chrono::steady_clock::time_point t0_;
  std::string last_;
};

using CommandFn = std::function<int(const std::vector<std::string>& argv)>;
struct Command {
  std::string name;
  std::string usage;    ///< one line, e.g. "info INPUT... [--out DIR]"
  std::string summary;  ///< what it does
  CommandFn run;
};
/// Registers a subcommand (called from a static initialiser in its cmd_<name>.cpp).
bool register_command(Command command);
const std::map<std::string, Command>& commands();

}  // namespace symhex::cli
