// symhex: hex-meshes quasi-axisymmetric assemblies by exploiting their symmetry.
// Exit codes: 0 success, 1 bad input, 2 bad usage, 3 internal error (a bug).
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli.h"

using namespace symhex;

static void print_help(std::FILE* to) {
  std::fprintf(to, "usage: symhex COMMAND INPUT... [options]\n\ncommands:\n");
  for (const auto& [name, c] : cli::commands())
    std::fprintf(to, "  symhex %-56s %s\n", c.usage.c_str(), c.summary.c_str());
  std::fprintf(to, "\nEach command writes DIR/report.json (--out DIR, default: the current folder).\n"
                   "Exit codes: 0 success, 1 bad input, 2 bad usage, 3 internal error.\n");
}

int main(int argc, char** argv) {
  if (argc < 2) {
    print_help(stderr);
    return 2;
  }
  const std::string name = argv[1];
  if (name == "help" || name == "--help" || name == "-h") {
    print_help(stdout);
    return 0;
  }
  auto it = cli::commands().find(name);
  if (it == cli::commands().end()) {
    std::fprintf(stderr, "symhex: unknown command '%s' (see 'symhex help')\n", name.c_str());
    return 2;
  }
  std::vector<std::string> args(argv + 2, argv + argc);
  try {
    return it->second.run(args);
  } catch (const Error& e) {
    std::fprintf(stderr, "symhex %s: %s\n", name.c_str(), e.what());
    return e.exit_code();
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "symhex %s: out of memory\n", name.c_str());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "symhex %s: internal error: %s\n", name.c_str(), e.what());
    return 3;
  }
}
