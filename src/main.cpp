// knudsen: event-driven MD and hydrodynamics of a horizontal array of inelastic rods
// (Eshuis et al., Phys. Rev. E 80, 011302 (2009)).
#include <cstdio>
#include <exception>
#include <string>

#include "common/command.h"
#include "common/error.h"
#include "common/output.h"
#include "common/params.h"

int main(int argc, char** argv) {
  using namespace knudsen;
  const std::string usage =
      std::string("usage: knudsen COMMAND [options]   (knudsen COMMAND --help)\ncommands:\n") +
      command_list();
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::fputs(usage.c_str(), argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  if (std::string(argv[1]) == "--version") {
    std::printf("knudsen %s\n", version());
    return 0;
  }
  CommandFn fn = find_command(argv[1]);
  if (!fn) {
    std::fprintf(stderr, "knudsen: error: unknown command '%s' (commands: see knudsen --help)\n",
                 argv[1]);
    return 2;
  }
  try {
    return fn(argc, argv);
  } catch (const HelpRequested& h) {
    std::fputs(h.text.c_str(), stdout);
    return 0;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "knudsen %s: error: %s\n", argv[1], e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "knudsen %s: internal error: %s\n", argv[1], e.what());
    return 1;
  }
}
