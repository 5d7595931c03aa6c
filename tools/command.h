// Sub-command registry for the `sdhcal` binary. Each tools/<name>.cc defines its gflags and
// registers one Command with SDHCAL_REGISTER_COMMAND; main.cc dispatches.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace sdhcal::tools {

struct Command {
  std::string name;                ///< sub-command name, e.g. "convert"
  std::string summary;             ///< one line for `sdhcal help`
  std::string usage;               ///< usage line(s) shown by `sdhcal help NAME`
  std::vector<std::string> flags;  ///< gflags this command reads (others are rejected)
  /// (flag, value): defaults this command gives shared flags, e.g. `energy` evaluates all
  /// events where `report` evaluates the half not trained on. Set before help and parsing,
  /// so the help shows them and gflags' is_default still means "not given". "= {}": the
  /// commands that leave it out do not trip -Wmissing-field-initializers.
  std::vector<std::pair<std::string, std::string>> defaults = {};
  /// Flags of `flags` that the provenance records only when given: an option that is off by
  /// default then leaves the outputs of the runs without it as they were, byte for byte.
  std::vector<std::string> recorded_when_given = {};
  std::function<int()> run;        ///< runs after flags are parsed; returns the exit code
  /// The command's outputs are one OutputTransaction: renamed into place together when run
  /// returns 0, removed otherwise. false for chains that read their own outputs (the demo
  /// commits each step with AllOrNothing, app/steps.h).
  bool all_or_nothing = true;
  int order = 100;                 ///< position in `sdhcal help` (SPEC §8 order)
};

/// Adds a command; returns true so it can initialise a static.
bool RegisterCommand(Command command);
/// All commands, in help order.
std::vector<const Command*> AllCommands();
/// The command called `name`, or nullptr.
const Command* FindCommand(const std::string& name);

/// The geometry flags (defined in common_flags.cc). Inline, so that it is initialised before
/// any command registers at static-initialisation time, whatever the link order.
inline const std::vector<std::string> kGeometryFlags = {
    "layers",    "layer_pitch_cm", "pads_x",      "pads_y", "pad_pitch_cm",
    "asic_pads", "absorber_cm",    "lambda_i_cm", "x0_cm",  "thresholds_pc"};

/// The binary as it was invoked (argv[0], e.g. "build/sdhcal"), set by main.cc: commands that
/// print command lines for a user to repeat (the demo) spell the binary so, and the lines run
/// as printed from the same folder. "sdhcal" until set.
const std::string& InvokedAs();
void SetInvokedAs(std::string argv0);

/// Concatenates flag lists.
std::vector<std::string> Flags(std::initializer_list<std::vector<std::string>> lists);

}  // namespace sdhcal::tools

#define SDHCAL_CONCAT_INNER(a, b) a##b
#define SDHCAL_CONCAT(a, b) SDHCAL_CONCAT_INNER(a, b)
/// Registers a Command at static-initialisation time.
#define SDHCAL_REGISTER_COMMAND(...)                                       \
  static const bool SDHCAL_CONCAT(sdhcal_registered_command_, __LINE__) = \
      ::sdhcal::tools::RegisterCommand(__VA_ARGS__)
