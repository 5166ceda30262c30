// The hydrofit command-line front end: dispatch to the registered commands
// (src/cli/*_command.cc), the overview, `help COMMAND`, `--version`.

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "cli/command_line.h"
#include "cli/command_registry.h"
#include "hydrofit/errors.h"

namespace {

using hydrofit::cli::Command;
using hydrofit::cli::CommandLine;

// simulate, irf, fit and record first (the main commands), then the
// others by name.
std::vector<Command> Commands() {
  std::vector<Command> commands = hydrofit::cli::RegisteredCommands();
  auto rank = [](const Command& c) {
    const char* main_ones[] = {"simulate", "irf", "fit", "record"};
    for (int i = 0; i < 4; ++i) {
      if (std::strcmp(c.name, main_ones[i]) == 0) return i;
    }
    return 4;
  };
  std::sort(commands.begin(), commands.end(),
            [&](const Command& a, const Command& b) {
              if (rank(a) != rank(b)) return rank(a) < rank(b);
              return std::strcmp(a.name, b.name) < 0;
            });
  return commands;
}

const Command* Find(const std::string& name) {
  for (const Command& c : hydrofit::cli::RegisteredCommands()) {
    if (name == c.name) return &c;
  }
  return nullptr;
}

// Runs `c` with its definitions handed to `inspect` instead of parsing.
void Inspect(const Command& c, std::function<void(const CommandLine&)> inspect) {
  CommandLine::inspector = &inspect;
  c.run({});
  CommandLine::inspector = nullptr;
}

std::string CommandNames() {
  std::string s;
  for (const Command& c : Commands()) s += (s.empty() ? "" : ", ") + std::string(c.name);
  return s;
}

// The overview: every command's synopsis and summary, from its definitions.
void PrintMainHelp(FILE* to) {
  std::fprintf(to,
               "hydrofit %s - time-domain simulation and identification of "
               "floating platforms\n\n"
               "usage: hydrofit COMMAND [ARGS] [--help]\n"
               "       hydrofit help COMMAND\n\n"
               "commands:\n",
               HYDROFIT_VERSION);
  for (const Command& c : Commands()) {
    Inspect(c, [&](const CommandLine& cl) {
      std::fprintf(to, "  %s\n", cl.Synopsis().c_str());
    });
    std::fprintf(to, "%s\n",
                 hydrofit::cli::Wrap(c.summary, 78, 6, 6).c_str());
  }
  std::fputs(
      "\n"
      "options:\n"
      "  -h, --help     this help; 'hydrofit COMMAND --help' or 'hydrofit help\n"
      "                 COMMAND' for a command\n"
      "  -V, --version  print the version\n"
      "\n"
      "Every command takes --flag VALUE or --flag=VALUE, -o/--out, -q/--quiet\n"
      "and -h/--help; those that read a case or fit file take --set\n"
      "KEY.PATH=VALUE.\n"
      "\n"
      "Exit status: 0 on success, 1 for bad input or a usage error (the\n"
      "message names the file, key, value and what was expected), 2 for a\n"
      "diverged simulation, 3 for other failures. Documentation: docs/\n"
      "(docs/cli.md, docs/case_reference.md).\n",
      to);
}

// `hydrofit help [--markdown] [COMMAND]`.
int Help(const std::vector<std::string>& args) {
  bool markdown = false;
  std::string name;
  for (const std::string& a : args) {
    if (a == "--markdown") {
      markdown = true;
    } else if (name.empty() && !a.empty() && a[0] != '-') {
      name = a;
    } else {
      std::fprintf(stderr,
                   "hydrofit help: unexpected argument '%s'; expected "
                   "'hydrofit help [--markdown] [COMMAND]'\n",
                   a.c_str());
      return 1;
    }
  }
  if (name.empty() && !markdown) {
    PrintMainHelp(stdout);
    return 0;
  }
  std::vector<Command> chosen;
  if (name.empty()) {
    chosen = Commands();
  } else if (const Command* c = Find(name)) {
    chosen.push_back(*c);
  } else {
    std::fprintf(stderr,
                 "hydrofit help: unknown command '%s'; expected one of: %s\n",
                 name.c_str(), CommandNames().c_str());
    return 1;
  }
  for (size_t i = 0; i < chosen.size(); ++i) {
    Inspect(chosen[i], [&](const CommandLine& cl) {
      if (markdown) {
        std::fputs(((i ? "\n" : "") + cl.Markdown()).c_str(), stdout);
      } else {
        std::fputs(cl.Help().c_str(), stdout);
      }
    });
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    PrintMainHelp(stderr);
    return 1;
  }
  if (args[0] == "--help" || args[0] == "-h") {
    PrintMainHelp(stdout);
    return 0;
  }
  if (args[0] == "--version" || args[0] == "-V") {
    std::printf("hydrofit %s\n", HYDROFIT_VERSION);
    return 0;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  if (command == "help") return Help(args);
  const Command* c = Find(command);
  if (c == nullptr) {
    std::fprintf(stderr,
                 "hydrofit: unknown command '%s'; expected one of: %s, help. "
                 "See 'hydrofit --help'\n",
                 command.c_str(), CommandNames().c_str());
    return 1;
  }
  try {
    return c->run(args);
  } catch (const hydrofit::InputError& e) {
    std::fprintf(stderr, "hydrofit %s: error: %s\n", command.c_str(), e.what());
    return 1;
  } catch (const hydrofit::DivergenceError& e) {
    std::fprintf(stderr, "hydrofit %s: error: %s\n", command.c_str(), e.what());
    return 2;
  } catch (const hydrofit::InterruptedError& e) {
    std::fprintf(stderr, "hydrofit %s: %s\n", command.c_str(), e.what());
    return 128 + e.signal();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hydrofit %s: error: %s\n", command.c_str(), e.what());
    return 3;
  }
}
