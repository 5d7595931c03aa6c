// `sdhcal`: dispatches to a sub-command, checks that every flag given on the command line
// belongs to it, parses gflags, and turns errors into one clear message and exit code 1.
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "reco/event.h"
#include "reco/io/atomic_file.h"
#include "tools/command.h"

namespace sdhcal::tools {
namespace {

// Flags every sub-command accepts (gflags' own and glog's).
const std::vector<std::string> kUniversalFlags = {"flagfile", "v", "logtostderr",
                                                  "minloglevel", "stderrthreshold"};

void PrintCommandList(std::FILE* out) {
  std::fprintf(out,
               "sdhcal: SDHCAL Hough-transform tracking, efficiency maps and energy "
               "calibration\n\nUsage: sdhcal COMMAND [--flag=value ...]\n\nCommands:\n");
  for (const Command* c : AllCommands()) {
    std::fprintf(out, "  %-10s %s\n", c->name.c_str(), c->summary.c_str());
  }
  std::fprintf(out, "  %-10s %s\n", "help", "list the commands, or show one command's flags");
  std::fprintf(out,
               "\nRun 'sdhcal help COMMAND' or 'sdhcal COMMAND --help' for its flags. Every "
               "command\naccepts --flagfile=FILE (see configs/).\n");
}

void PrintCommandHelp(const Command& c) {
  std::printf("sdhcal %s: %s\n\nUsage:\n  %s\n\nFlags:\n", c.name.c_str(), c.summary.c_str(),
              c.usage.c_str());
  for (const std::string& name : c.flags) {
    gflags::CommandLineFlagInfo info;
    if (!gflags::GetCommandLineFlagInfo(name.c_str(), &info)) continue;
    std::string def = info.default_value;
    if (info.type == "double") def = FormatDouble(std::stod(def));
    std::printf("  --%s (%s, default \"%s\")\n      %s\n", name.c_str(), info.type.c_str(),
                def.c_str(), info.description.c_str());
  }
  std::printf("  --flagfile=FILE\n      read flags from FILE (configs/*.flags)\n");
}

// Returns the flag name of a "--name=value" / "-name" argument, or "" for a positional one.
std::string FlagName(const std::string& arg) {
  if (arg.size() < 2 || arg[0] != '-') return "";
  size_t start = arg[1] == '-' ? 2 : 1;
  std::string name = arg.substr(start, arg.find('=') - start);
  if (name.rfind("no", 0) == 0 && !gflags::GetCommandLineFlagInfo(name.c_str(), nullptr) &&
      gflags::GetCommandLineFlagInfo(name.substr(2).c_str(), nullptr)) {
    name = name.substr(2);  // --nogrow style booleans
  }
  return name;
}

int Main(int argc, char** argv) {
  if (argc < 2) {
    PrintCommandList(stderr);
    return 2;
  }
  const std::string name = argv[1];
  if (name == "help" || name == "--help" || name == "-h") {
    if (argc == 2 || name != "help") {
      PrintCommandList(stdout);
      return 0;
    }
    const Command* c = FindCommand(argv[2]);
    if (!c) {
      std::fprintf(stderr, "sdhcal: unknown command '%s' (run 'sdhcal help')\n", argv[2]);
      return 2;
    }
    PrintCommandHelp(*c);
    return 0;
  }
  const Command* command = FindCommand(name);
  if (!command) {
    std::fprintf(stderr, "sdhcal: unknown command '%s' (run 'sdhcal help')\n", name.c_str());
    return 2;
  }
  for (int a = 2; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--help" || arg == "-h" || arg == "-help") {
      PrintCommandHelp(*command);
      return 0;
    }
    const std::string flag = FlagName(arg);
    if (flag.empty()) {
      std::fprintf(stderr, "sdhcal %s: unexpected argument '%s' (flags are --name=value)\n",
                   name.c_str(), arg.c_str());
      return 2;
    }
    const bool known = std::find(command->flags.begin(), command->flags.end(), flag) !=
                           command->flags.end() ||
                       std::find(kUniversalFlags.begin(), kUniversalFlags.end(), flag) !=
                           kUniversalFlags.end();
    if (!known) {
      std::fprintf(stderr, "sdhcal %s: unknown flag --%s (run 'sdhcal help %s')\n",
                   name.c_str(), flag.c_str(), name.c_str());
      return 2;
    }
  }
  // gflags sees "sdhcal-NAME" as argv[0] and the flags after the sub-command.
  std::vector<char*> args;
  std::string program = "sdhcal " + name;
  args.push_back(program.data());
  for (int a = 2; a < argc; ++a) args.push_back(argv[a]);
  int n = static_cast<int>(args.size());
  char** p = args.data();
  gflags::SetUsageMessage("sdhcal " + name + " (run 'sdhcal help " + name + "')");
  gflags::ParseCommandLineFlags(&n, &p, true);
  FLAGS_logtostderr = true;
  google::InitGoogleLogging(program.c_str());
  InstallCleanupSignalHandlers();
  try {
    return command->run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sdhcal %s: error: %s\n", name.c_str(), e.what());
    return 1;
  }
}

}  // namespace
}  // namespace sdhcal::tools

int main(int argc, char** argv) { return sdhcal::tools::Main(argc, argv); }
