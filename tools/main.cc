// `sdhcal`: dispatches to a sub-command, checks that every flag given on the command line
// belongs to it, parses gflags, and turns errors into one clear message and exit code 1.
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/event.h"
#include "core/provenance.h"
#include "io/atomic_file.h"
#include "io/input_trace.h"
#include "io/output_transaction.h"
#include "tools/command.h"
#include "tools/common_flags.h"
#include "tools/log_lines.h"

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
  std::fprintf(out, "  %-10s %s\n", "version", "print the version of this build (also --version)");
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

// Command::defaults. A value gflags refuses is a bug in the registration, not a user error.
void ApplyCommandDefaults(const Command& c) {
  for (const auto& [flag, value] : c.defaults) {
    CHECK(!gflags::SetCommandLineOptionWithMode(flag.c_str(), value.c_str(),
                                                gflags::SET_FLAGS_DEFAULT)
               .empty())
        << "sdhcal " << c.name << ": bad default '" << value << "' for --" << flag;
  }
}

// Returns the flag name of a "--name=value" / "-name" argument, or "" for a positional one.
std::string FlagName(const std::string& arg) {
  if (arg.size() < 2 || arg[0] != '-') return "";
  size_t start = arg[1] == '-' ? 2 : 1;
  std::string name = arg.substr(start, arg.find('=') - start);
  // GetCommandLineFlagInfo writes into its second argument, so it must not be null (it was,
  // and --noise_hits crashed).
  gflags::CommandLineFlagInfo info;
  if (name.rfind("no", 0) == 0 && !gflags::GetCommandLineFlagInfo(name.c_str(), &info) &&
      gflags::GetCommandLineFlagInfo(name.substr(2).c_str(), &info) && info.type == "bool") {
    name = name.substr(2);  // --nogrow style booleans
  }
  return name;
}

bool IsKnownFlag(const Command& command, const std::string& flag) {
  return std::find(command.flags.begin(), command.flags.end(), flag) != command.flags.end() ||
         std::find(kUniversalFlags.begin(), kUniversalFlags.end(), flag) !=
             kUniversalFlags.end();
}

// Checks the value of `arg` ("--name=value", "--name" or "--noname" for a boolean) for
// `flag`, so that gflags, which prints its own message and exits, never sees a bad one.
// `where` prefixes the message ("FILE:LINE: " in a flagfile, "" on the command line).
void CheckFlagValue(const std::string& arg, const std::string& flag, const std::string& where) {
  gflags::CommandLineFlagInfo info;
  gflags::GetCommandLineFlagInfo(flag.c_str(), &info);
  const size_t eq = arg.find('=');
  std::string value;
  if (eq != std::string::npos) {
    value = arg.substr(eq + 1);
  } else if (info.type == "bool") {
    const size_t start = arg.size() > 1 && arg[1] == '-' ? 2 : 1;
    value = arg.substr(start) == flag ? "true" : "false";  // --name or --noname
  } else {
    throw std::invalid_argument(where + "--" + flag + " needs a value (--" + flag + "=...)");
  }
  // Sets the value now only to validate it; gflags sets it again, in order, below.
  if (gflags::SetCommandLineOption(flag.c_str(), value.c_str()).empty()) {
    throw std::invalid_argument(where + "bad value '" + Printable(value) + "' for --" + flag +
                                " (" + info.type + ")");
  }
  // One rule for every floating flag (issue 35): NaN would turn a cut off (every comparison
  // with it is false) and no setting of the toolkit means anything at infinity.
  if (info.type == "double" && !std::isfinite(std::strtod(value.c_str(), nullptr))) {
    throw std::invalid_argument(where + "bad value '" + Printable(value) + "' for --" + flag +
                                " (double): must be a finite number");
  }
}

// Flags that never change a result: where files are (inputs and outputs), how the work is
// spread (threads, batches, shards, the SIMD level: every level gives the same bits) and what
// is shown while it runs. Every other flag of a command is recorded in its outputs' provenance
// (core/provenance.h), so that the outputs of any --threads value and the shards of one run
// carry the same record.
const std::vector<std::string> kNotResultFlags = {
    "input",    "output",   "output_dir", "features",     "tracks",           "truth",
    "standard", "ht",       "constants",  "samples",      "effmap",           "hit_maps",
    "threads",  "batch_events", "shard",  "simd",         "progress",         "progress_seconds",
    "full_report", "flagfile", "figure"};

// The provenance of this run: the command and the value of every flag that can change its
// result, after parsing (command line, flagfiles and the command's defaults alike).
Provenance RunProvenance(const Command& command) {
  Provenance p;
  p.version = std::string(SdhcalVersion());
  p.command = command.name;
  for (const std::string& flag : command.flags) {
    if (std::find(kNotResultFlags.begin(), kNotResultFlags.end(), flag) != kNotResultFlags.end()) {
      continue;
    }
    gflags::CommandLineFlagInfo info;
    if (!gflags::GetCommandLineFlagInfo(flag.c_str(), &info)) continue;
    if (info.is_default && std::find(command.recorded_when_given.begin(),
                                     command.recorded_when_given.end(),
                                     flag) != command.recorded_when_given.end()) {
      continue;
    }
    // gflags prints doubles with 17 digits (0.10000000000000001): the shortest exact text.
    std::string value = info.current_value;
    if (info.type == "double") value = FormatDouble(std::stod(value));
    p.settings.emplace_back(flag, value);
  }
  return p;
}

constexpr int kMaxFlagfileDepth = 8;
constexpr std::streamoff kMaxFlagfileBytes = 1 << 20;

// Checks a --flagfile before gflags reads it, so that every problem is reported as
// "FILE:LINE: reason": a missing file, a line that is not --name[=value], a flag that the
// command does not take, a bad value, or a flagfile that includes itself. (gflags would
// take a line without a leading '-' as a program-name filter and silently ignore the
// flags after it, and recurse forever on a self-inclusion.)
void CheckFlagfile(const Command& command, const std::string& path,
                   std::vector<std::string>* open_files) {
  if (std::find(open_files->begin(), open_files->end(), path) != open_files->end() ||
      static_cast<int>(open_files->size()) >= kMaxFlagfileDepth) {
    throw std::invalid_argument(open_files->back() + ": --flagfile=" + path +
                                " includes itself (or nests deeper than " +
                                std::to_string(kMaxFlagfileDepth) + ")");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot open flagfile");
  in.seekg(0, std::ios::end);
  if (in.tellg() > kMaxFlagfileBytes) {
    throw std::invalid_argument(path + ": flagfile larger than " +
                                std::to_string(kMaxFlagfileBytes) + " bytes");
  }
  in.seekg(0, std::ios::beg);
  open_files->push_back(path);
  std::string line;
  long line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const auto where = [&] { return path + ":" + std::to_string(line_no) + ": "; };
    const size_t b = line.find_first_not_of(" \t\r");
    if (b == std::string::npos || line[b] == '#') continue;
    line = line.substr(b, line.find_last_not_of(" \t\r") + 1 - b);
    const std::string flag = FlagName(line);
    if (flag.empty() || flag.find_first_of(" \t") != std::string::npos) {
      throw std::invalid_argument(where() + "expected --name=value, got '" + Printable(line) +
                                  "'");
    }
    if (!IsKnownFlag(command, flag)) {
      throw std::invalid_argument(where() + "unknown flag --" + flag + " for 'sdhcal " +
                                  command.name + "'");
    }
    const size_t eq = line.find('=');
    if (flag == "flagfile") {
      if (eq == std::string::npos) throw std::invalid_argument(where() + "--flagfile needs =FILE");
      CheckFlagfile(command, line.substr(eq + 1), open_files);
      continue;
    }
    CheckFlagValue(line, flag, where());
  }
  open_files->pop_back();
}

int Main(int argc, char** argv) {
  if (argc < 2) {
    PrintCommandList(stderr);
    return 2;
  }
  SetInvokedAs(argv[0]);
  const std::string name = argv[1];
  if (name == "version" || name == "--version") {
    std::printf("sdhcal %s\n", std::string(SdhcalVersion()).c_str());
    return 0;
  }
  if (name == "help" || name == "--help" || name == "-h") {
    if (argc == 2 || name != "help") {
      PrintCommandList(stdout);
      return 0;
    }
    const Command* c = FindCommand(argv[2]);
    if (!c) {
      std::fprintf(stderr, "sdhcal: unknown command '%s' (run 'sdhcal help')\n",
                   Printable(argv[2]).c_str());
      return 2;
    }
    ApplyCommandDefaults(*c);
    PrintCommandHelp(*c);
    return 0;
  }
  const Command* command = FindCommand(name);
  if (!command) {
    std::fprintf(stderr, "sdhcal: unknown command '%s' (run 'sdhcal help')\n",
                 Printable(name).c_str());
    return 2;
  }
  ApplyCommandDefaults(*command);
  for (int a = 2; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--help" || arg == "-h" || arg == "-help") {
      PrintCommandHelp(*command);
      return 0;
    }
    const std::string flag = FlagName(arg);
    if (flag.empty()) {
      std::fprintf(stderr, "sdhcal %s: unexpected argument '%s' (flags are --name=value)\n",
                   name.c_str(), Printable(arg).c_str());
      return 2;
    }
    if (!IsKnownFlag(*command, flag)) {
      std::fprintf(stderr, "sdhcal %s: unknown flag --%s (run 'sdhcal help %s')\n",
                   name.c_str(), Printable(flag).c_str(), name.c_str());
      return 2;
    }
    if (flag == "flagfile") continue;  // checked below, line by line
    try {
      CheckFlagValue(arg, flag, "");
    } catch (const std::exception& e) {
      std::fprintf(stderr, "sdhcal %s: error: %s\n", name.c_str(), MessageLine(e.what()).c_str());
      return 2;
    }
  }
  for (int a = 2; a < argc; ++a) {
    const std::string arg = argv[a];
    if (FlagName(arg) != "flagfile") continue;
    const size_t eq = arg.find('=');
    try {
      if (eq == std::string::npos) throw std::invalid_argument("--flagfile needs =FILE");
      std::vector<std::string> open_files;
      CheckFlagfile(*command, arg.substr(eq + 1), &open_files);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "sdhcal %s: error: %s\n", name.c_str(), MessageLine(e.what()).c_str());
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
  // Messages for the user (notes, warnings, skipped events, dropped hits) go through glog to
  // stderr as plain lines: --minloglevel=1 hides the notes, =2 the warnings too, and
  // --v=1 adds the detail of VLOG(1). Results go to files and stdout.
  try {
    DeriveGeometryDefaults();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sdhcal %s: error: %s\n", name.c_str(), MessageLine(e.what()).c_str());
    return 1;
  }
  SetProcessProvenance(RunProvenance(*command));
  google::InitGoogleLogging(program.c_str());
  RouteLogLines();
  InstallCleanupSignalHandlers();
  try {
    if (!command->all_or_nothing) return command->run();
    OutputTransaction outputs;
    const int status = command->run();
    if (status == 0) outputs.Commit();
    return status;
  } catch (const std::bad_alloc&) {  // names the file being read (io/input_trace.h)
    std::fprintf(stderr, "sdhcal %s: error: out of memory%s\n", name.c_str(),
                 OutOfMemoryContext());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sdhcal %s: error: %s\n", name.c_str(), MessageLine(e.what()).c_str());
    return 1;
  }
}

}  // namespace
}  // namespace sdhcal::tools

int main(int argc, char** argv) { return sdhcal::tools::Main(argc, argv); }
