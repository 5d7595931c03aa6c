// Reads the example .slcio files that LCIO ships (written by LCIO itself at versions 0.9 to
// 2.13) and checks every count against SUMMARY.txt and every SimCalorimeterHit of the first
// three events of examples_python_test.slcio against LCIO's dumpevent print-out.
#include "io/lcio_walk.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace sdhcal::lcio {
namespace {

const std::string kDataDir = std::string(SDHCAL_SHARED_DATA) + "/lcio";

#define SKIP_WITHOUT_DATA(file)                                               \
  if (!std::filesystem::exists(kDataDir + "/" + (file))) {                    \
    GTEST_SKIP() << "LCIO example data absent: " << kDataDir << "/" << (file) \
                 << " (the shared data folder is not beside this checkout)";  \
  }

// ---------------------------------------------------------------- SUMMARY.txt

struct ExpectedCollection {
  std::string name, type;
  long count = 0;    // elements (per event) or total elements (totals)
  int n_events = 0;  // totals only
};
struct ExpectedEvent {
  int run = 0, event = 0, n_collections = 0;
  std::string detector;
  std::vector<ExpectedCollection> collections;
};
struct ExpectedFile {
  std::map<std::string, int> records;
  std::map<uint32_t, int> options;
  std::string version;
  int n_run_headers = 0, first_run = 0, n_events = 0;
  std::string run_detector;
  std::vector<ExpectedEvent> first_events;
  std::vector<ExpectedCollection> totals;
  long total_elements = -1;
};

std::map<std::string, ExpectedFile> ParseSummary(const std::string& path) {
  std::ifstream in(path);
  std::map<std::string, ExpectedFile> files;
  ExpectedFile* f = nullptr;
  enum { kNone, kEvent, kTotals } section = kNone;
  const std::regex file_re(R"re(^FILE: (\S+))re");
  const std::regex records_re(R"re(^\s+SIO records: (.*)$)re");
  const std::regex record_item_re(R"re((\w+) x(\d+))re");
  const std::regex options_re(R"re(^\s+record options .*\): (.*)$)re");
  const std::regex option_item_re(R"re((\d+): (\d+) records)re");
  const std::regex version_re(R"re(^\s+LCIO version in block headers: (\S+))re");
  const std::regex runs_re(R"re(^\s+run headers: (\d+)\s+run (-?\d+) detector "(.*)")re");
  const std::regex events_re(R"re(^\s+events: (\d+))re");
  const std::regex event_re(
      R"re(^\s+-- event (-?\d+) run (-?\d+) detector "(.*)": (\d+) collections)re");
  const std::regex totals_re(R"re(^\s+TOTALS over all)re");
  const std::regex total_re(R"re(^\s+total elements, all collections: (\d+))re");
  const std::regex coll_re(R"re(^\s+(\S+)\s+(\S+)\s+(\d+)\s*$)re");
  const std::regex tcoll_re(R"re(^\s+(\S+)\s+(\S+)\s+(\d+) ev\s+(\d+)\s*$)re");
  std::string line;
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_search(line, m, file_re)) {
      f = &files[m[1]];
      section = kNone;
      continue;
    }
    if (!f) continue;
    if (std::regex_search(line, m, records_re)) {
      const std::string items = m[1];
      for (std::sregex_iterator it(items.begin(), items.end(), record_item_re), end; it != end;
           ++it) {
        f->records[(*it)[1]] = std::stoi((*it)[2]);
      }
    } else if (std::regex_search(line, m, options_re)) {
      const std::string items = m[1];
      for (std::sregex_iterator it(items.begin(), items.end(), option_item_re), end; it != end;
           ++it) {
        f->options[static_cast<uint32_t>(std::stoul((*it)[1]))] = std::stoi((*it)[2]);
      }
    } else if (std::regex_search(line, m, version_re)) {
      f->version = m[1];
    } else if (std::regex_search(line, m, runs_re)) {
      f->n_run_headers = std::stoi(m[1]);
      f->first_run = std::stoi(m[2]);
      f->run_detector = m[3];
    } else if (std::regex_search(line, m, events_re)) {
      f->n_events = std::stoi(m[1]);
    } else if (std::regex_search(line, m, event_re)) {
      f->first_events.push_back(
          ExpectedEvent{std::stoi(m[2]), std::stoi(m[1]), std::stoi(m[4]), m[3], {}});
      section = kEvent;
    } else if (std::regex_search(line, m, totals_re)) {
      section = kTotals;
    } else if (std::regex_search(line, m, total_re)) {
      f->total_elements = std::stol(m[1]);
      section = kNone;
    } else if (section == kTotals && std::regex_search(line, m, tcoll_re)) {
      f->totals.push_back(ExpectedCollection{m[1], m[2], std::stol(m[4]), std::stoi(m[3])});
    } else if (section == kEvent && std::regex_search(line, m, coll_re)) {
      f->first_events.back().collections.push_back(
          ExpectedCollection{m[1], m[2], std::stol(m[3]), 0});
    }
  }
  return files;
}

TEST(LcioWalkTest, EveryExampleFileMatchesSummary) {
  SKIP_WITHOUT_DATA("SUMMARY.txt");
  const auto expected = ParseSummary(kDataDir + "/SUMMARY.txt");
  ASSERT_EQ(expected.size(), 4u) << "SUMMARY.txt should describe the four example files";
  for (const auto& [name, want] : expected) {
    SCOPED_TRACE(name);
    ASSERT_FALSE(want.records.empty());
    ASSERT_FALSE(want.totals.empty());
    ASSERT_GT(want.total_elements, 0);
    const FileSummary got = WalkFile(kDataDir + "/" + name);
    EXPECT_EQ(got.records, want.records);
    EXPECT_EQ(got.record_options, want.options);
    ASSERT_EQ(got.block_versions.size(), 1u);
    EXPECT_EQ(VersionString(got.block_versions.begin()->first), want.version);
    ASSERT_EQ(static_cast<int>(got.run_headers.size()), want.n_run_headers);
    EXPECT_EQ(got.run_headers[0].run, want.first_run);
    EXPECT_EQ(got.run_headers[0].detector, want.run_detector);
    ASSERT_EQ(static_cast<int>(got.events.size()), want.n_events);

    ASSERT_EQ(want.first_events.size(), 3u);
    for (size_t e = 0; e < want.first_events.size(); ++e) {
      SCOPED_TRACE("event index " + std::to_string(e));
      const ExpectedEvent& we = want.first_events[e];
      const EventSummary& ge = got.events[e];
      EXPECT_EQ(ge.run, we.run);
      EXPECT_EQ(ge.event, we.event);
      EXPECT_EQ(ge.detector, we.detector);
      ASSERT_EQ(static_cast<int>(ge.collections.size()), we.n_collections);
      ASSERT_EQ(we.collections.size(), ge.collections.size());
      std::map<std::string, std::pair<std::string, long>> g, w;
      for (const auto& c : ge.collections) g[c.name] = {c.type, c.n_elements};
      for (const auto& c : we.collections) w[c.name] = {c.type, c.count};
      EXPECT_EQ(g, w);
    }

    // Totals over all events: type, events holding the collection, elements.
    std::map<std::string, std::tuple<std::string, int, long>> totals;
    long all = 0;
    for (const EventSummary& ev : got.events) {
      for (const CollectionSummary& c : ev.collections) {
        auto& [type, n_events, n] = totals[c.name];
        type = c.type;
        ++n_events;
        n += c.n_elements;
        all += c.n_elements;
      }
    }
    std::map<std::string, std::tuple<std::string, int, long>> want_totals;
    for (const auto& c : want.totals) want_totals[c.name] = {c.type, c.n_events, c.count};
    EXPECT_EQ(totals, want_totals);
    EXPECT_EQ(all, want.total_elements);
  }
}

// ---------------------------------------------------------------- dumpevent

// LCIO prints cell IDs as "dec, setw(8), setfill('0')" and the energy as "%+.3e".
std::string Id8(int32_t v) {
  std::ostringstream s;
  s << std::dec << std::setw(8) << std::setfill('0') << v;
  return s.str();
}
std::string Energy(float e) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.3e", static_cast<double>(e));
  return buf;
}

TEST(LcioWalkTest, SimCalorimeterHitsMatchDumpevent) {
  SKIP_WITHOUT_DATA("examples_python_test.dumpevent_first3.txt");
  // (event number, collection) -> printed rows "cellId0|cellId1|energy".
  std::map<std::pair<int, std::string>, std::vector<std::string>> dumped;
  {
    std::ifstream in(kDataDir + "/examples_python_test.dumpevent_first3.txt");
    const std::regex event_re(R"re(^\s+Event\s+:\s+(-?\d+) - run:)re");
    const std::regex coll_re(R"re(^ collection name : (\S+))re");
    const std::regex row_re(
        R"re(^ \[\d{8}\] \|([0-9-]{8,})\|([0-9-]{8,})\|([+-][0-9.]+e[+-]\d+)\|)re");
    std::string line, collection;
    int event = -1;
    bool simcal = false;
    std::smatch m;
    while (std::getline(in, line)) {
      if (std::regex_search(line, m, event_re)) {
        event = std::stoi(m[1]);
        simcal = false;
      } else if (std::regex_search(line, m, coll_re)) {
        collection = m[1];
        simcal = false;
      } else if (line.find("print out of SimCalorimeterHit collection") != std::string::npos) {
        simcal = true;
        dumped[{event, collection}];
      } else if (simcal && std::regex_search(line, m, row_re)) {
        dumped[{event, collection}].push_back(std::string(m[1]) + "|" + std::string(m[2]) + "|" +
                                              std::string(m[3]));
      }
    }
  }
  ASSERT_EQ(dumped.size(), 24u) << "8 SimCalorimeterHit collections in each of 3 events";

  std::map<std::pair<int, std::string>, std::vector<std::string>> decoded;
  size_t event_index = 0;
  int last_event = -1;
  WalkFile(
      kDataDir + "/examples_python_test.slcio",
      [&](const EventSummary& ev, const CollectionSummary& c, const CollectionHeader& h,
          uint32_t version, SioCursor* in) {
        if (ev.event != last_event) {
          if (last_event >= 0) ++event_index;
          last_event = ev.event;
        }
        if (event_index >= 3 || c.type != kSimCalorimeterHitType) return;
        auto& rows = decoded[{ev.event, c.name}];
        for (uint32_t n = 0; n < h.n_elements; ++n) {
          const SimCalorimeterHitData hit = ReadSimCalorimeterHit(in, h.flag, version);
          rows.push_back(Id8(hit.cell_id0) + "|" + Id8(hit.cell_id1) + "|" + Energy(hit.energy));
        }
        EXPECT_TRUE(in->at_end()) << c.name << ": bytes left after the last hit";
      });
  ASSERT_EQ(decoded.size(), dumped.size());
  size_t compared = 0;
  for (const auto& [key, rows] : dumped) {
    SCOPED_TRACE("event " + std::to_string(key.first) + " " + key.second);
    ASSERT_TRUE(decoded.count(key));
    const auto& mine = decoded[key];
    // dumpevent prints at most 1000 hits of a collection.
    ASSERT_EQ(rows.size(), std::min<size_t>(mine.size(), 1000));
    for (size_t n = 0; n < rows.size(); ++n) {
      ASSERT_EQ(mine[n], rows[n]) << "hit " << n;
    }
    compared += rows.size();
  }
  EXPECT_GT(compared, 8000u);
}

// Bytes corrupted inside a real LCIO file are reported with the record and offset.
TEST(LcioWalkTest, CorruptRealFileNamesRecordAndOffset) {
  SKIP_WITHOUT_DATA("tests_data_test_no_random_access.slcio");
  std::ifstream in(kDataDir + "/tests_data_test_no_random_access.slcio", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_EQ(bytes.size(), 2384u);
  // The siodump gives record 4 (LCEvent) at byte 520: overwrite its marker.
  bytes[520 + 4] = 0;
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("sdhcal_lcio_walk_corrupt_" + std::to_string(::getpid()) + ".slcio"))
                               .string();
  std::ofstream(path, std::ios::binary) << bytes;
  try {
    WalkFile(path);
    FAIL() << "no error";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("record 4 at byte 520"), std::string::npos) << what;
    EXPECT_NE(what.find("bad record marker"), std::string::npos) << what;
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace sdhcal::lcio
