// crater: explicit dynamics of hexahedra and SPH for fragment impacts, from LS-DYNA decks.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "app/command.hpp"

namespace {

void usage() {
  std::printf("crater %s: explicit hexahedral FE + SPH solver for LS-DYNA keyword decks\n\n", CRATER_VERSION);
  std::printf("usage: crater COMMAND [ARGS]\n\ncommands:\n");
  for (const auto& c : crater::app::commands()) std::printf("  %-10s %s\n", c.name.c_str(), c.summary.c_str());
  std::printf("\n`crater COMMAND --help` shows a command's arguments.\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "-h" || args[0] == "--help" || args[0] == "help") {
    usage();
    return args.empty() ? crater::app::kExitUsage : crater::app::kExitOk;
  }
  if (args[0] == "--version") args[0] = "version";
  for (const auto& c : crater::app::commands()) {
    if (c.name != args[0]) continue;
    std::vector<std::string> rest(args.begin() + 1, args.end());
    for (const auto& a : rest)
      if ((a == "-h" || a == "--help") && !(c.own_help && !rest.empty() && rest[0] != a)) {
        std::printf("usage: crater %s\n\n%s\n", c.usage.c_str(), c.summary.c_str());
        return crater::app::kExitOk;
      }
    try {
      return c.run(rest);
    } catch (const std::exception& e) {
      // A bug, not a deck problem: say so plainly rather than die with an abort.
      std::fprintf(stderr, "crater %s: internal error: %s\n", c.name.c_str(), e.what());
      return 3;
    }
  }
  std::fprintf(stderr, "crater: unknown command '%s' (crater --help lists them)\n", args[0].c_str());
  return crater::app::kExitUsage;
}
