// One case of a bad-input matrix and the promise it is checked against (issue 9, issue 16):
// exit non-zero and not by a signal, no crash or sanitizer report, within 10 s, one message
// naming the file and the place (or the flag), and no output or temporary file left.
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "core/printable.h"
#include "tests/robustness/robust_files.h"

namespace sdhcal::robust {

struct BadCase {
  std::string name;
  std::function<void(const fs::path& dir)> setup;  ///< writes the inputs into dir
  std::string args;      ///< sdhcal arguments; "{d}" is replaced by the folder
  std::string location;  ///< expected in the message, e.g. "in.csv:3"
  std::string message;   ///< expected in the message
};

inline void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

inline std::string Expand(std::string s, const fs::path& dir) {
  for (size_t p; (p = s.find("{d}")) != std::string::npos;) s.replace(p, 3, dir.string());
  return s;
}

inline std::function<void(const fs::path&)> Text(const std::string& name,
                                                 const std::string& text) {
  return [=](const fs::path& dir) { testing::WriteText(dir / name, text); };
}

/// Several setups in a row.
inline std::function<void(const fs::path&)> All(
    std::vector<std::function<void(const fs::path&)>> setups) {
  return [=](const fs::path& dir) {
    for (const auto& f : setups) f(dir);
  };
}

/// Runs the case and checks the promise.
inline void ExpectFailsCleanly(const BadCase& c) {
  const fs::path dir = testing::ScratchDir();
  c.setup(dir);
  const std::vector<std::string> inputs = testing::ListDir(dir);
  const RunResult r = RunSdhcal(Expand(c.args, dir), 30);
  EXPECT_NE(r.status, 0) << r.output;
  EXPECT_LT(r.status, 124) << "killed or crashed (status " << r.status << "): " << r.output;
  EXPECT_FALSE(LooksLikeACrash(r.output)) << r.output;
  EXPECT_LT(r.seconds, 10.0) << "took " << r.seconds << " s";
  EXPECT_NE(r.output.find(c.location), std::string::npos)
      << "location '" << c.location << "' not in: " << r.output.substr(0, 2000);
  EXPECT_NE(r.output.find(c.message), std::string::npos)
      << "message '" << c.message << "' not in: " << r.output.substr(0, 2000);
  // One line: the message, and nothing of the hostile bytes (a newline) spilled into it.
  const size_t first = r.output.find('\n');
  EXPECT_TRUE(first == std::string::npos || first + 1 == r.output.size())
      << "more than one line: " << r.output.substr(0, 2000);
  // Printable and bounded (class 8): no control byte but that newline, and at most the
  // message limit (core/printable.h) plus the "sdhcal COMMAND: error: " prefix.
  EXPECT_LE(r.output.size(), kMaxMessageBytes + 80) << r.output.substr(0, 2000);
  for (size_t n = 0; n + 1 < r.output.size(); ++n) {
    const unsigned char c = static_cast<unsigned char>(r.output[n]);
    if (c < 0x20 || c == 0x7f) {
      ADD_FAILURE() << "control byte " << int{c} << " at " << n << ": " << r.output.substr(0, 2000);
      break;
    }
  }
  EXPECT_EQ(testing::ListDir(dir), inputs) << "an output (or a temporary file) was left behind";
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

}  // namespace sdhcal::robust
