#include "io/features_csv.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <unistd.h>
#include <fstream>
#include <string>

#include "io/input_error.h"

namespace sdhcal {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("sdhcal_features_test_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

const char kHeader[] =
    "run,event,particle,energy_gev,nhit,n1,n2,n3,nht,nht1,nht2,nht3,ntracks,shower_start";

EventFeatures Row(uint64_t event) {
  EventFeatures f;
  f.run = 712;
  f.event = event;
  f.particle = "pi-";
  f.energy_gev = 40.5;
  f.n1 = 400 + event;
  f.n2 = 100;
  f.n3 = 30;
  f.nhit = f.n1 + f.n2 + f.n3;
  f.nht1 = 40;
  f.nht2 = 3;
  f.nht3 = 1;
  f.nht = 44;
  f.ntracks = 3;
  f.shower_start = event % 2 ? -1 : 7;
  f.extra = {0.1 * event, -2.5};
  return f;
}

TEST(FeaturesCsvTest, RoundTripsEveryField) {
  const std::string path = TempPath("rt.csv");
  FeaturesWriter writer(path, {"cog_x_cm", "length"});
  for (uint64_t e = 0; e < 5; ++e) writer.Write(Row(e));
  EXPECT_FALSE(std::filesystem::exists(path));  // atomic: nothing under the final name yet
  writer.Close();
  std::vector<EventFeatures> rows;
  auto extra = ReadFeatures(path, [&](const EventFeatures& f) { rows.push_back(f); });
  EXPECT_EQ(extra, (std::vector<std::string>{"cog_x_cm", "length"}));
  ASSERT_EQ(rows.size(), 5u);
  for (uint64_t e = 0; e < 5; ++e) {
    const EventFeatures want = Row(e);
    const EventFeatures& got = rows[e];
    EXPECT_EQ(got.run, want.run);
    EXPECT_EQ(got.event, want.event);
    EXPECT_EQ(got.particle, want.particle);
    EXPECT_EQ(got.energy_gev, want.energy_gev);
    EXPECT_EQ(got.nhit, want.nhit);
    EXPECT_EQ(got.n1, want.n1);
    EXPECT_EQ(got.nht3, want.nht3);
    EXPECT_EQ(got.ntracks, want.ntracks);
    EXPECT_EQ(got.shower_start, want.shower_start);
    EXPECT_EQ(got.extra, want.extra);
    EXPECT_EQ(got.n1_prime(), want.n1 - want.nht1);
  }
  EXPECT_EQ(ReadAllFeatures({path, path}).size(), 10u);
  std::filesystem::remove(path);
}

TEST(FeaturesCsvTest, AcceptsCommentsAndCrlf) {
  const std::string path = TempPath("crlf.csv");
  WriteText(path, std::string("# run=3\r\n") + kHeader + "\r\n3,1,pi-,10,6,3,2,1,1,1,0,0,1,4\r\n");
  auto rows = ReadAllFeatures({path});
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].nhit, 6);
  std::filesystem::remove(path);
}

// Each malformed file must fail with "file:line: ..." naming what is wrong.
struct BadCase {
  std::string body;
  std::string expect;  // substring of the message, after "path:"
};

TEST(FeaturesCsvTest, MalformedFilesGiveFileLineErrors) {
  const std::string good = "3,1,pi-,10,6,3,2,1,1,1,0,0,1,4\n";
  const std::vector<BadCase> cases = {
      {"", "no header line"},
      {"run,event\n", "1: header has 2 columns"},
      {std::string(kHeader).replace(0, 3, "rum") + "\n", "1: header column 1 is 'rum'"},
      {std::string(kHeader) + ",x,x\n", "1: duplicate header column 'x'"},
      {std::string(kHeader) + "\n" + good + "3,2,pi-,10,6,3,2\n", "3: row has 7 columns"},
      {std::string(kHeader) + "\n3,1,pi-,ten,6,3,2,1,1,1,0,0,1,4\n",
       "2: column 'energy_gev': expected a number (got 'ten')"},
      {std::string(kHeader) + "\n3,1,pi-,10,6,3,2,-1,1,1,0,0,1,4\n", "2: column 'n3': must be >= 0"},
      {std::string(kHeader) + "\n3,1,pi-,10,7,3,2,1,1,1,0,0,1,4\n",
       "2: inconsistent counts: n1+n2+n3 = 6 but nhit = 7"},
      {std::string(kHeader) + "\n3,1,pi-,10,6,3,2,1,2,1,0,0,1,4\n",
       "2: inconsistent counts: nht1+nht2+nht3"},
      {std::string(kHeader) + "\n3,1,pi-,10,6,5,1,0,1,0,0,1,1,4\n", "exceeds n_t"},
      {std::string(kHeader) + "\n3,1,pi-,10,6,3,2,1,1,1,0,0,1,-2\n",
       "2: column 'shower_start': must be >= -1"},
      {std::string(kHeader) + "\n3,1.5,pi-,10,6,3,2,1,1,1,0,0,1,4\n",
       "2: column 'event': expected an integer"},
      {std::string(kHeader) + "\n" + good + "\n" + good, "3: empty line inside the table"},
  };
  const std::string path = TempPath("bad.csv");
  for (const auto& c : cases) {
    WriteText(path, c.body);
    try {
      ReadAllFeatures({path});
      ADD_FAILURE() << "no error for: " << c.body;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(path + ":", 0), 0u) << what;
      EXPECT_NE(what.find(c.expect), std::string::npos) << what << " | wanted: " << c.expect;
    }
  }
  std::filesystem::remove(path);
  EXPECT_THROW(ReadAllFeatures({TempPath("missing.csv")}), InputError);
}

TEST(FeaturesCsvTest, FilesWithDifferentExtraColumnsAreInconsistent) {
  const std::string a = TempPath("a.csv"), b = TempPath("b.csv");
  WriteText(a, std::string(kHeader) + ",x\n");
  WriteText(b, std::string(kHeader) + ",y\n");
  EXPECT_THROW(ReadAllFeatures({a, b}), InputError);
  std::filesystem::remove(a);
  std::filesystem::remove(b);
}

TEST(FeaturesCsvTest, UnclosedWriterLeavesNoFile) {
  const std::string path = TempPath("unclosed.csv");
  {
    FeaturesWriter writer(path, {"a", "b"});
    writer.Write(Row(1));
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace sdhcal
