#include "cli.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <unistd.h>

namespace symhex::cli {

namespace fs = std::filesystem;

static std::map<std::string, Command>& registry() {
  static std::map<std::string, Command> r;
  return r;
}
bool register_command(Command command) {
  std::string name = command.name;
  registry()[name] = std::move(command);
  return true;
}
const std::map<std::string, Command>& commands() { return registry(); }

Args parse_args(const std::vector<std::string>& argv, const ArgSpec& spec, const std::string& command) {
  Args a;
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& s = argv[i];
    if (s.rfind("--", 0) == 0 && s.size() > 2) {
      std::string name = s.substr(2), value;
      bool inline_value = false;
      if (auto eq = name.find('='); eq != std::string::npos) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
        inline_value = true;
      }
      if (spec.with_value.count(name)) {
        if (!inline_value) {
          if (i + 1 >= argv.size()) throw UsageError(command + ": option --" + name + " needs a value");
          value = argv[++i];
        }
        a.values[name] = value;
      } else if (spec.flags.count(name)) {
        if (inline_value) throw UsageError(command + ": option --" + name + " takes no value");
        a.flags.insert(name);
      } else {
        throw UsageError(command + ": unknown option --" + name);
      }
    } else {
      a.positional.push_back(s);
    }
  }
  if (static_cast<int>(a.positional.size()) < spec.min_positional)
    throw UsageError(command + ": missing input (see 'symhex help')");
  return a;
}

double Args::positive_number(const std::string& name, double fallback) const {
  auto it = values.find(name);
  if (it == values.end()) return fallback;
  char* end = nullptr;
  double v = std::strtod(it->second.c_str(), &end);
  if (it->second.empty() || *end != '\0' || !std::isfinite(v) || !(v > 0))
    throw UsageError("--" + name + " '" + it->second + "': expected a positive number");
  return v;
}

int Args::positive_integer(const std::string& name, int fallback) const {
  auto it = values.find(name);
  if (it == values.end()) return fallback;
  char* end = nullptr;
  long v = std::strtol(it->second.c_str(), &end, 10);
  if (it->second.empty() || *end != '\0' || v <= 0 || v > 1000000)
    throw UsageError("--" + name + " '" + it->second + "': expected a positive integer");
  return static_cast<int>(v);
}

bool axis_given(const Args& args) { return args.values.count("axis") && args.value("axis") != "auto"; }
Axis axis_from_args(const Args& args) { return parse_axis(args.value("axis")); }

Json axis_json(const Axis& axis) {
  return {{"point", Json::array({axis.point.x, axis.point.y, axis.point.z})},
          {"direction", Json::array({axis.direction.x, axis.direction.y, axis.direction.z})}};
}

OutputDir::OutputDir(const std::string& dir, const std::vector<std::string>& inputs)
    : dir_(dir.empty() ? fs::path(".") : fs::path(dir)) {
  for (const auto& in : inputs) {
    std::error_code ec;
    fs::path p = fs::weakly_canonical(in, ec);
    inputs_.push_back(ec ? fs::path(in) : p);
  }
}

OutputDir::~OutputDir() {
  if (committed_) return;
  std::error_code ec;
  for (auto& [tmp, fin] : pending_) fs::remove(tmp, ec);
  if (created_dir_ && fs::is_empty(dir_, ec)) fs::remove(dir_, ec);
}

std::string OutputDir::path_for(const std::string& name) {
  std::error_code ec;
  if (!fs::exists(dir_)) {
    fs::create_directories(dir_, ec);
    if (ec) throw InputError(dir_.string() + ": cannot create output folder: " + ec.message());
    created_dir_ = true;
  } else if (!fs::is_directory(dir_)) {
    throw UsageError("--out " + dir_.string() + ": not a folder");
  }
  fs::path fin = dir_ / name;
  fs::path canon = fs::weakly_canonical(fin, ec);
  for (const auto& in : inputs_)
    if (!ec && canon == in) throw UsageError(fin.string() + ": refusing to overwrite an input file");
  fs::path tmp = dir_ / ("." + name + ".partial." + std::to_string(::getpid()));
  pending_.emplace_back(tmp, fin);
  return tmp.string();
}

void OutputDir::write_json(const std::string& name, const Json& json) {
  write_text(name, json.dump(2) + "\n");
}

void OutputDir::write_text(const std::string& name, const std::string& text) {
  std::string tmp = path_for(name);
  std::ofstream out(tmp, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw InputError(tmp + ": cannot write");
}

void OutputDir::commit() {
  for (auto& [tmp, fin] : pending_) {
    std::error_code ec;
    fs::rename(tmp, fin, ec);
    if (ec) throw InputError(fin.string() + ": cannot write: " + ec.message());
  }
  committed_ = true;
}

std::vector<std::string> OutputDir::final_paths() const {
  std::vector<std::string> r;
  for (auto& [tmp, fin] : pending_) r.push_back(fin.string());
  return r;
}

void Timings::start(const std::string& stage) {
  current_ = stage;
  t0_ = std::chrono::steady_clock::now();
}
void Timings::stop() {
  double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  done_.emplace_back(current_, s);
}
Json Timings::to_json() const {
  Json j = Json::object();
  for (auto& [k, v] : done_) j[k] = j.contains(k) ? j[k].get<double>() + v : v;
  return j;
}

Progress::Progress(bool quiet) : quiet_(quiet), t0_(std::chrono::steady_clock::now()) {}
Progress::~Progress() {
  if (printed_) std::fprintf(stderr, "\n");
}
void Progress::operator()(const std::string& stage, double fraction) {
  if (quiet_) return;
  double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  if (elapsed < 1.0) return;
  char line[160];
  std::snprintf(line, sizeof line, "\rsymhex: %-14s %3.0f%%", stage.c_str(), 100.0 * fraction);
  if (last_ == line) return;
  last_ = line;
  std::fputs(line, stderr);
  std::fflush(stderr);
  printed_ = true;
}

}  // namespace symhex::cli
