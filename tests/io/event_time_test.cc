// The optional per-event time (Event::time_ns, docs/FORMAT.md "Event time"): every hit format
// round-trips it, files without it read back without it (and keep their bytes), and the
// readers and writers refuse what would not come back the same.
#include <gtest/gtest.h>

#include <fstream>
#include <optional>

#include "io/hit_io.h"
#include "io/input_error.h"
#include "io/output_transaction.h"
#include "tests/test_files.h"

namespace sdhcal {
namespace {

using sdhcal::testing::ReadText;
using sdhcal::testing::ScratchDir;

RunMetadata Metadata() {
  RunMetadata m;
  m.Set("run", "42");
  m.Set("particle", "pi-");
  return m;
}

std::vector<Event> Events(bool with_time) {
  std::vector<Event> events;
  // Times as a spill clock gives them, and a negative and a 2^48 × 200 ns one (a raw DIF's
  // absolute BCID at its largest): the whole int64 range a format must keep.
  const int64_t times[] = {0, 123456789200, -400, 281474976710655LL * 200};
  for (int e = 0; e < 4; ++e) {
    Event ev;
    ev.run = 42;
    ev.event = static_cast<uint64_t>(10 + 3 * e);
    for (int h = 0; h <= e; ++h) {
      Hit hit;
      hit.i = static_cast<uint8_t>(h);
      hit.j = static_cast<uint8_t>(2 * h);
      hit.k = static_cast<uint8_t>(e);
      hit.threshold = static_cast<uint8_t>(1 + h % 3);
      ev.hits.push_back(hit);
    }
    if (with_time) ev.time_ns = times[e];
    events.push_back(ev);
  }
  return events;
}

std::vector<Event> ReadAll(const std::string& path, bool* has_time) {
  auto r = OpenHitReader(path, Geometry{});
  *has_time = r->has_time();
  std::vector<Event> out;
  Event e;
  while (r->Next(&e)) out.push_back(e);
  r.reset();
  ForgetInput(path);
  return out;
}

class EventTimeRoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(EventTimeRoundTrip, WithAndWithoutTime) {
  const auto dir = ScratchDir();
  for (bool with_time : {false, true}) {
    const std::string path = (dir / ("t" + std::to_string(with_time) + GetParam())).string();
    const std::vector<Event> events = Events(with_time);
    {
      auto w = CreateHitWriter(path, Metadata(), false, with_time);
      for (const Event& e : events) w->Write(e);
      w->Close();
    }
    bool has_time = !with_time;
    const std::vector<Event> back = ReadAll(path, &has_time);
    EXPECT_EQ(has_time, with_time);
    ASSERT_EQ(back.size(), events.size());
    for (size_t e = 0; e < events.size(); ++e) {
      EXPECT_EQ(back[e].event, events[e].event);
      EXPECT_EQ(back[e].hits, events[e].hits);
      EXPECT_EQ(back[e].time_ns, events[e].time_ns) << GetParam() << " event " << e;
    }
  }
}

TEST_P(EventTimeRoundTrip, WriterWithoutTimesIgnoresThemAndKeepsItsBytes) {
  // A file written without the time column is the same whether the events had times or not:
  // the outputs of every writer that does not ask for times are as before.
  const auto dir = ScratchDir();
  const std::string a = (dir / ("a" + GetParam())).string();
  const std::string b = (dir / ("b" + GetParam())).string();
  for (const auto& [path, timed] : {std::pair{a, false}, std::pair{b, true}}) {
    auto w = CreateHitWriter(path, Metadata(), false);
    for (const Event& e : Events(timed)) w->Write(e);
    w->Close();
  }
  EXPECT_EQ(ReadText(a), ReadText(b));
}

TEST_P(EventTimeRoundTrip, WriterWithTimesRefusesAnEventWithout) {
  const auto dir = ScratchDir();
  const std::string path = (dir / ("c" + GetParam())).string();
  auto w = CreateHitWriter(path, Metadata(), false, true);
  std::vector<Event> events = Events(true);
  events[1].time_ns.reset();
  w->Write(events[0]);
  try {
    w->Write(events[1]);
    FAIL() << "an event without a time was written";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("event 13: has no time"), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, EventTimeRoundTrip, ::testing::Values(".csv", ".h5", ".slcio"),
                         [](const auto& info) { return info.param.substr(1); });

TEST(EventTimeCsv, ColumnIsOptionalAndOneTimePerEvent) {
  const auto dir = ScratchDir();
  const std::string good = (dir / "good.csv").string();
  std::ofstream(good) << "# run=5\nevent,i,j,k,threshold,time_ns\n0,1,1,0,1,700\n0,2,1,0,2,700\n"
                         "4,3,3,3,3,900\n";
  bool has_time = false;
  const std::vector<Event> events = ReadAll(good, &has_time);
  EXPECT_TRUE(has_time);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].time_ns, std::optional<int64_t>(700));
  EXPECT_EQ(events[1].time_ns, std::optional<int64_t>(900));
  EXPECT_EQ(events[0].hits.size(), 2u);

  const std::string bad = (dir / "bad.csv").string();
  std::ofstream(bad) << "# run=5\nevent,i,j,k,threshold,time_ns\n0,1,1,0,1,700\n0,2,1,0,2,701\n";
  try {
    ReadAll(bad, &has_time);
    FAIL() << "two times in one event were read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:4: time_ns=701 differs from 700"),
              std::string::npos)
        << e.what();
  }
  ForgetInput(bad);
}

}  // namespace
}  // namespace sdhcal
