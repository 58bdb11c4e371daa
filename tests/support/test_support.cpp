#include "support/test_support.h"

#include <sys/wait.h>

#include <algorithm>
#include <atomic>
#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace symhex::test {

namespace fs = std::filesystem;

fs::path source_dir() { return SYMHEX_SOURCE_DIR; }
fs::path binary_dir() { return SYMHEX_BINARY_DIR; }

fs::path bundled_example(const std::string& name) {
  fs::path p = binary_dir() / "examples" / name;
  if (!fs::exists(p)) FAIL("bundled example missing: " << p << " (built by target symhex_examples)");
  return p;
}

fs::path shared_data(const std::string& relative) {
  fs::path p = fs::path(SYMHEX_SHARED_DATA_DIR) / relative;
  if (!fs::exists(p)) FAIL("shared data missing: " << p << " (expected ../shared/data beside the clone)");
  return p;
}

fs::path fresh_dir(const std::string& tag) {
  static std::atomic<int> counter{0};
  fs::path p = binary_dir() / "test_output" /
               (tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

static std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') q += "'\\''";
    else q += c;
  }
  return q + "'";
}

RunResult run_command(const std::string& command) {
  fs::path dir = fresh_dir("run");
  fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  std::string full = command + " </dev/null >" + shell_quote(out.string()) + " 2>" + shell_quote(err.string());
  int status = std::system(full.c_str());
  RunResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  fs::remove_all(dir);
  return r;
}

RunResult run_symhex(const std::vector<std::string>& args) {
  std::string cmd = shell_quote(SYMHEX_CLI);
  for (const auto& a : args) cmd += " " + shell_quote(a);
  return run_command(cmd);
}

RunResult run_python(const std::string& script, const std::vector<std::string>& args) {
  std::string cmd = std::string(SYMHEX_SYSTEM_PYTHON) + " " + shell_quote(script);
  for (const auto& a : args) cmd += " " + shell_quote(a);
  return run_command(cmd);
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> list_dir(const fs::path& dir) {
  std::vector<std::string> names;
  if (!fs::exists(dir)) return names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace symhex::test
