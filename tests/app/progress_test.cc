// app/progress.h: the line's fields, the ETA from the current rate, the heartbeat of plain
// lines, and the absence of escape codes in a log. The clock is injected, so nothing sleeps.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

// The tests link the libraries, not the tools' object library (tests/CMakeLists.txt); the
// one file under test is compiled here. It depends on core/ only.
#include "app/progress.cc"  // NOLINT(build/include)

namespace sdhcal::app {
namespace {

// A clock advanced by hand and the text written, each piece with the time it was written.
class FakeTerminal {
 public:
  ProgressOptions Options(ProgressStyle style, double heartbeat_seconds = 30) {
    ProgressOptions o;
    o.style = style;
    o.heartbeat_seconds = heartbeat_seconds;
    o.clock = [this] { return now; };
    o.write = [this](std::string_view text) { writes.emplace_back(now, std::string(text)); };
    return o;
  }
  std::string Text() const {
    std::string all;
    for (const auto& [t, text] : writes) all += text;
    return all;
  }
  double now = 1000;  // not 0: the progress must work from any clock origin
  std::vector<std::pair<double, std::string>> writes;
};

bool HasEscapes(const std::string& text) {
  return text.find('\033') != std::string::npos || text.find('\r') != std::string::npos;
}

TEST(ProgressTest, EtaFollowsTheCurrentRateNotTheAverageSinceTheStart) {
  FakeTerminal term;
  Progress p("sdhcal reco", 10000, term.Options(ProgressStyle::kPlain));
  uint64_t done = 0;
  // 100 events/s for 20 s, then 20 events/s for 10 s, one update every 0.5 s.
  for (int step = 1; step <= 60; ++step) {
    term.now += 0.5;
    done += step <= 40 ? 50 : 10;
    p.Update(done);
  }
  ASSERT_EQ(done, 2200u);
  // The rate of the last 5 s: 20 events/s, so 7800 events take 390 s. (The average since
  // the start, 2200 / 30 s, would say 106 s.)
  EXPECT_DOUBLE_EQ(p.Rate(), 20.0);
  EXPECT_DOUBLE_EQ(p.SecondsLeft(), 390.0);
  EXPECT_EQ(p.Line(), "sdhcal reco: 2200 / 10000 events (22.0 %), 20.0 events/s, 6 min 30 s left");
  // Back to 100 events/s: within one window the ETA says so again.
  for (int step = 0; step < 10; ++step) {
    term.now += 0.5;
    done += 50;
    p.Update(done);
  }
  EXPECT_DOUBLE_EQ(p.Rate(), 100.0);
  EXPECT_DOUBLE_EQ(p.SecondsLeft(), (10000.0 - 2700.0) / 100.0);
}

TEST(ProgressTest, RateSpansTheWindowWhenUpdatesAreSparse) {
  FakeTerminal term;
  Progress p("sdhcal simulate", 1000, term.Options(ProgressStyle::kPlain));
  // One batch every 8 s (longer than the window): the rate is that of the last batch.
  term.now += 8;
  p.Update(100);
  term.now += 8;
  p.Update(300);
  EXPECT_DOUBLE_EQ(p.Rate(), 200.0 / 8);
  EXPECT_DOUBLE_EQ(p.SecondsLeft(), 700 / 25.0);
}

TEST(ProgressTest, PlainLinesAfterTheFirstSecondEveryHeartbeatAndAtTheEnd) {
  FakeTerminal term;
  const double start = term.now;
  {
    Progress p("sdhcal reco", 0, term.Options(ProgressStyle::kPlain, 10));
    for (int step = 1; step <= 70; ++step) {  // 35 s, 0.5 s apart
      term.now += 0.5;
      p.Update(step * 10);
    }
    p.Finish();
    p.Finish();  // once
  }
  std::vector<double> at;
  for (const auto& [t, text] : term.writes) {
    at.push_back(t - start);
    EXPECT_EQ(text.back(), '\n') << text;
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
    EXPECT_FALSE(HasEscapes(text)) << text;
  }
  EXPECT_EQ(at, (std::vector<double>{1, 10, 20, 30, 35}));
  // Unknown total: done and rate, no percentage, no ETA.
  EXPECT_EQ(term.writes[1].second, "sdhcal reco: 200 events, 20.0 events/s\n");
  // The last line: the average rate of the run and its duration.
  EXPECT_EQ(term.writes.back().second, "sdhcal reco: 700 events, 20.0 events/s, done in 35 s\n");
}

TEST(ProgressTest, HeartbeatsKeepTheirCadenceWhateverTheCalls) {
  FakeTerminal term;
  const double start = term.now;
  Progress p("sdhcal simulate", 100, term.Options(ProgressStyle::kPlain, 30));
  for (const double t : {0.3, 0.6, 29.0, 31.0, 58.0, 95.0, 96.0, 121.0}) {
    term.now = start + t;
    p.Update(static_cast<uint64_t>(t));
  }
  std::vector<double> at;
  for (const auto& [t, text] : term.writes) at.push_back(t - start);
  // The first line at the first call after 1 s; then one per 30 s slot that had a call.
  EXPECT_EQ(at, (std::vector<double>{29, 31, 95, 121}));
}

TEST(ProgressTest, ARunThatFailsAtOncePrintsNothing) {
  FakeTerminal term;
  {
    Progress p("sdhcal reco", 50, term.Options(ProgressStyle::kPlain));
    term.now += 0.4;
    p.Update(3);
    // No Finish: the command threw, and its error is the only line.
  }
  EXPECT_TRUE(term.writes.empty()) << term.Text();
}

TEST(ProgressTest, ShortRunGetsItsLastLine) {
  FakeTerminal term;
  Progress p("sdhcal convert", 40, term.Options(ProgressStyle::kPlain));
  term.now += 0.5;
  p.Update(40);
  p.Finish();
  ASSERT_EQ(term.writes.size(), 1u);
  EXPECT_EQ(term.writes[0].second,
            "sdhcal convert: 40 / 40 events (100.0 %), 80.0 events/s, done in 0.5 s\n");
}

TEST(ProgressTest, InPlaceRedrawsAFewTimesASecondAndClearsAtTheEnd) {
  FakeTerminal term;
  Progress p("sdhcal simulate", 1000, term.Options(ProgressStyle::kInPlace));
  for (int step = 1; step <= 100; ++step) {  // 1 s, 10 ms apart
    term.now += 0.01;
    p.Update(step);
  }
  // 0.25 s between redraws: 4 in a second (a few more from rounding at most).
  EXPECT_GE(term.writes.size(), 3u);
  EXPECT_LE(term.writes.size(), 5u);
  for (const auto& [t, text] : term.writes) {
    EXPECT_EQ(text.rfind("\r\033[Ksdhcal simulate: ", 0), 0u) << text;
    EXPECT_EQ(text.find('\n'), std::string::npos) << text;
  }
  EXPECT_NE(term.writes.back().second.find("events/s"), std::string::npos);
  EXPECT_NE(term.writes.back().second.find("left"), std::string::npos);
  p.Finish();
  EXPECT_EQ(term.writes.back().second, "\r\033[K");
}

TEST(ProgressTest, NeverPrintsNothingButStillTimes) {
  FakeTerminal term;
  Progress p("sdhcal reco", 10, term.Options(ProgressStyle::kNone, 1));
  for (int step = 1; step <= 10; ++step) {
    term.now += 1;
    p.Update(step);
  }
  p.Finish();
  EXPECT_TRUE(term.writes.empty()) << term.Text();
  EXPECT_DOUBLE_EQ(p.Seconds(), 10.0);
}

TEST(ProgressTest, LineWithoutARateYet) {
  FakeTerminal term;
  Progress p("sdhcal report", 3, term.Options(ProgressStyle::kPlain), "steps");
  EXPECT_EQ(p.Line(), "sdhcal report: 0 / 3 steps (0.0 %)");
  EXPECT_LT(p.SecondsLeft(), 0);
  term.now += 4;
  p.Update(1);
  EXPECT_EQ(p.Line(), "sdhcal report: 1 / 3 steps (33.3 %), 0.25 steps/s, 8.0 s left");
}

TEST(ProgressTest, StalledRunHasNoEta) {
  FakeTerminal term;
  Progress p("sdhcal reco", 100, term.Options(ProgressStyle::kPlain));
  term.now += 1;
  p.Update(10);
  for (int step = 0; step < 20; ++step) {  // 10 s without progress
    term.now += 0.5;
    p.Update(10);
  }
  EXPECT_EQ(p.Rate(), 0.0);
  EXPECT_LT(p.SecondsLeft(), 0);
  EXPECT_EQ(p.Line(), "sdhcal reco: 10 / 100 events (10.0 %), 0.00 events/s");
}

TEST(ProgressTest, FormatDuration) {
  EXPECT_EQ(Progress::FormatDuration(0), "0.0 s");
  EXPECT_EQ(Progress::FormatDuration(4.26), "4.3 s");
  EXPECT_EQ(Progress::FormatDuration(42.4), "42 s");
  EXPECT_EQ(Progress::FormatDuration(187), "3 min 07 s");
  EXPECT_EQ(Progress::FormatDuration(7500), "2 h 05 min");
  EXPECT_EQ(Progress::FormatDuration(-3), "0.0 s");
}

TEST(ProgressTest, ModesAndStyles) {
  EXPECT_EQ(ParseProgressMode("auto"), ProgressMode::kAuto);
  EXPECT_EQ(ParseProgressMode("always"), ProgressMode::kAlways);
  EXPECT_EQ(ParseProgressMode("never"), ProgressMode::kNever);
  try {
    ParseProgressMode("sometimes");
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "--progress must be auto, always or never, got 'sometimes'");
  }
  EXPECT_EQ(ResolveProgressStyle(ProgressMode::kAuto, true), ProgressStyle::kInPlace);
  EXPECT_EQ(ResolveProgressStyle(ProgressMode::kAuto, false), ProgressStyle::kPlain);
  EXPECT_EQ(ResolveProgressStyle(ProgressMode::kAlways, true), ProgressStyle::kPlain);
  EXPECT_EQ(ResolveProgressStyle(ProgressMode::kAlways, false), ProgressStyle::kPlain);
  EXPECT_EQ(ResolveProgressStyle(ProgressMode::kNever, true), ProgressStyle::kNone);
  EXPECT_EQ(ResolveProgressStyle(ProgressMode::kNever, false), ProgressStyle::kNone);
}

// A log message clears an in-place line on stderr first (once), so that it does not land on
// the end of the line; the line comes back at the next redraw.
TEST(ProgressTest, AMessageClearsTheInPlaceLineOnStderrFirst) {
  double now = 0;
  ProgressOptions o;
  o.style = ProgressStyle::kInPlace;
  o.clock = [&now] { return now; };  // no writer: the line goes to stderr
  ::testing::internal::CaptureStderr();
  {
    Progress p("sdhcal test", 10, o);
    now = 1;
    p.Update(3);
    ClearProgressLineForMessage();
    ClearProgressLineForMessage();  // nothing drawn any more: nothing written
    now = 2;
    p.Update(6);
    p.Finish();
    ClearProgressLineForMessage();  // cleared by Finish: nothing written
  }
  const std::string err = ::testing::internal::GetCapturedStderr();
  const std::string clear = "\r\033[K";
  const size_t first = err.find(clear + "sdhcal test: 3 / 10");
  ASSERT_NE(first, std::string::npos) << err;
  const size_t line_end = err.find(clear, first + clear.size());
  ASSERT_NE(line_end, std::string::npos) << err;
  // Right after the first line: one clear (the message's), then the redraw.
  EXPECT_EQ(err.compare(line_end, 2 * clear.size() + 11, clear + clear + "sdhcal test"), 0)
      << err;
  size_t clears = 0;
  for (size_t at = err.find(clear); at != std::string::npos; at = err.find(clear, at + 1)) {
    ++clears;
  }
  EXPECT_EQ(clears, 4u) << err;  // draw, message, redraw, finish
}

}  // namespace
}  // namespace sdhcal::app
