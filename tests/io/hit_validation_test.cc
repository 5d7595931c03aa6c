// Every validation error of the hit readers, driven through `sdhcal convert`: the message
// names the file and the line (or dataset), the exit code is non-zero, and no output remains.
#include <hdf5.h>
#include <gtest/gtest.h>

#include "io/hit_io.h"
#include "tests/test_files.h"

namespace sdhcal {
namespace {

using sdhcal::testing::ListDir;
using sdhcal::testing::RunCommand;
using sdhcal::testing::ScratchDir;
using sdhcal::testing::WriteText;

struct CsvCase {
  const char* name;
  const char* text;
  const char* location;  // expected "in.csv:LINE" prefix, or "in.csv" alone
  const char* message;   // expected substring of the reason
};

const char kHeader[] = "# run=1\nevent,i,j,k,threshold\n";

class CsvValidationTest : public ::testing::TestWithParam<CsvCase> {};

TEST_P(CsvValidationTest, FailsWithLocatedMessageAndLeavesNoOutput) {
  const CsvCase& c = GetParam();
  const auto dir = ScratchDir();
  WriteText(dir / "in.csv", c.text);
  for (const char* out : {"out.h5", "out.csv"}) {
    std::string output;
    const int rc = RunCommand(std::string(SDHCAL_BINARY) + " convert --input=" +
                                  (dir / "in.csv").string() + " --output=" +
                                  (dir / out).string(),
                              &output);
    EXPECT_NE(rc, 0) << output;
    EXPECT_NE(output.find(c.location), std::string::npos) << "got: " << output;
    EXPECT_NE(output.find(c.message), std::string::npos) << "got: " << output;
    EXPECT_EQ(ListDir(dir), std::vector<std::string>{"in.csv"}) << "output left behind";
  }
}

std::string H(const char* rows) { return std::string(kHeader) + rows; }

// Owns the strings the table points to.
const std::vector<std::string>& Texts() {
  static const std::vector<std::string> t = {
      H("0,1,2,3,1\n0,a,2,3,1\n"),
      H("0,1,2,3,1x\n"),
      H("0,96,2,3,1\n"),
      H("0,1,-1,3,1\n"),
      H("0,1,2,48,1\n"),
      H("0,1,2,3,0\n"),
      H("0,1,2,3,4\n"),
      H("0,1,2,3,1\n0,5,5,5,2\n0,1,2,3,3\n"),
      H("2,1,2,3,1\n1,1,2,3,1\n"),
      H("1,1,2,3,1\n2,1,2,3,1\n1,4,4,4,1\n"),
      H("0,1,2,3,1\n0,1,2,3"),
      H("0,1,2,3\n"),
      H("0,1,2,3,1,7\n"),
      H("0,1,2,3,99999999999999999999\n"),
      H("-1,1,2,3,1\n"),
  };
  return t;
}

std::vector<CsvCase> Cases() {
  const auto& t = Texts();
  return {
      {"MissingColumn", "# run=1\nevent,i,j,threshold\n0,1,2,1\n", "in.csv:2", "missing column 'k'"},
      {"UnknownColumn", "event,i,j,k,threshold,energy\n", "in.csv:1", "unknown column 'energy'"},
      {"NonInteger", t[0].c_str(), "in.csv:4", "column 'i': 'a' is not an integer"},
      {"TrailingJunk", t[1].c_str(), "in.csv:3", "column 'threshold': '1x' is not an integer"},
      {"IOutOfRange", t[2].c_str(), "in.csv:3", "i=96 is outside 0 … 95"},
      {"JOutOfRange", t[3].c_str(), "in.csv:3", "j=-1 is outside 0 … 95"},
      {"KOutOfRange", t[4].c_str(), "in.csv:3", "k=48 is outside 0 … 47"},
      {"ThresholdZero", t[5].c_str(), "in.csv:3", "threshold=0 is outside 1 … 3"},
      {"ThresholdFour", t[6].c_str(), "in.csv:3", "threshold=4 is outside 1 … 3"},
      {"DuplicatePad", t[7].c_str(), "in.csv:5", "pad (i=1, j=2, k=3) appears twice in event 0"},
      {"EventsBackwards", t[8].c_str(), "in.csv:4", "event 1 after event 2"},
      {"EventsNotContiguous", t[9].c_str(), "in.csv:5", "event 1 after event 2"},
      {"TruncatedLastLine", t[10].c_str(), "in.csv:4", "truncated last line"},
      {"TooFewFields", t[11].c_str(), "in.csv:3", "expected 5 fields, found 4"},
      {"TooManyFields", t[12].c_str(), "in.csv:3", "expected 5 fields, found more"},
      {"Overflow", t[13].c_str(), "in.csv:3", "is out of range"},
      {"NegativeEvent", t[14].c_str(), "in.csv:3", "column 'event': '-1' is not an integer"},
      {"EmptyFile", "", "in.csv", "empty file: no header line"},
      {"BadMetadataLine", "# run\nevent,i,j,k,threshold\n", "in.csv:1", "'# key=value'"},
      {"BadRunNumber", "# run=abc\nevent,i,j,k,threshold\n", "in.csv", "'abc' is not an integer"},
  };
}

INSTANTIATE_TEST_SUITE_P(AllErrors, CsvValidationTest, ::testing::ValuesIn(Cases()),
                         [](const auto& info) { return std::string(info.param.name); });

// ---- HDF5: each broken file names the dataset.

void WriteValidH5(const std::string& path) {
  RunMetadata m;
  m.Set("run", "5");
  auto w = CreateHitWriter(path, m, false);
  Event e;
  e.run = 5;  // the writer refuses an event of another run than its metadata's
  e.event = 1;
  e.hits = {Hit{1, 2, 3, 1, -1}, Hit{4, 5, 6, 2, -1}};
  w->Write(e);
  e.event = 2;
  e.hits = {Hit{7, 8, 9, 3, -1}};
  w->Write(e);
  w->Close();
}

using Mutation = void (*)(hid_t file);

void DeleteHitsK(hid_t f) { H5Ldelete(f, "/hits/k", H5P_DEFAULT); }
void FloatHitsK(hid_t f) {
  H5Ldelete(f, "/hits/k", H5P_DEFAULT);
  hsize_t n = 3;
  hid_t space = H5Screate_simple(1, &n, nullptr);
  hid_t d = H5Dcreate2(f, "/hits/k", H5T_IEEE_F32LE, space, H5P_DEFAULT, H5P_DEFAULT,
                       H5P_DEFAULT);
  float v[3] = {3, 6, 9};
  H5Dwrite(d, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, v);
  H5Dclose(d);
  H5Sclose(space);
}
void WriteU64(hid_t f, const char* name, const std::vector<uint64_t>& v) {
  H5Ldelete(f, name, H5P_DEFAULT);
  hsize_t n = v.size();
  hid_t space = H5Screate_simple(1, &n, nullptr);
  hid_t d = H5Dcreate2(f, name, H5T_STD_U64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(d, H5T_NATIVE_UINT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Dclose(d);
  H5Sclose(space);
}
void OffsetsPastEnd(hid_t f) { WriteU64(f, "/events/first_hit", {0, 2, 7}); }
void OffsetsShort(hid_t f) { WriteU64(f, "/events/first_hit", {0, 2, 2}); }
void OffsetsWrongCount(hid_t f) { WriteU64(f, "/events/first_hit", {0, 3}); }
void EventsBackwards(hid_t f) { WriteU64(f, "/events/event", {5, 4}); }
void KOutOfRange(hid_t f) {
  uint8_t v[3] = {3, 60, 9};
  hid_t d = H5Dopen2(f, "/hits/k", H5P_DEFAULT);
  H5Dwrite(d, H5T_NATIVE_UINT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, v);
  H5Dclose(d);
}
void NoFormat(hid_t f) { H5Adelete(f, "format"); }

struct H5Case {
  const char* name;
  Mutation mutate;
  const char* message;
};

class Hdf5ValidationTest : public ::testing::TestWithParam<H5Case> {};

TEST_P(Hdf5ValidationTest, NamesTheDatasetAndLeavesNoOutput) {
  const auto dir = ScratchDir();
  const std::string in = (dir / "in.h5").string();
  WriteValidH5(in);
  hid_t f = H5Fopen(in.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  GetParam().mutate(f);
  H5Fclose(f);
  std::string output;
  const int rc = RunCommand(std::string(SDHCAL_BINARY) + " convert --input=" + in +
                                " --output=" + (dir / "out.csv").string(),
                            &output);
  EXPECT_NE(rc, 0) << output;
  EXPECT_NE(output.find("in.h5: "), std::string::npos) << output;
  EXPECT_NE(output.find(GetParam().message), std::string::npos) << "got: " << output;
  EXPECT_EQ(ListDir(dir), std::vector<std::string>{"in.h5"});
}

INSTANTIATE_TEST_SUITE_P(
    AllErrors, Hdf5ValidationTest,
    ::testing::Values(H5Case{"MissingDataset", DeleteHitsK, "dataset /hits/k: missing"},
                      H5Case{"MisTypedDataset", FloatHitsK, "dataset /hits/k: wrong type"},
                      H5Case{"OffsetPastEnd", OffsetsPastEnd,
                             "dataset /events/first_hit entry 2: offset 7 exceeds"},
                      H5Case{"OffsetsShortOfHits", OffsetsShort,
                             "dataset /events/first_hit entry 2: last offset is 2"},
                      H5Case{"OffsetCount", OffsetsWrongCount,
                             "dataset /events/first_hit: has 2 offsets"},
                      H5Case{"EventsBackwards", EventsBackwards,
                             "dataset /events/event entry 1: event 4 after event 5"},
                      H5Case{"ValueOutOfRange", KOutOfRange,
                             "dataset /hits/k entry 1: k=60 is outside 0 … 47"},
                      H5Case{"NotSdhcalFile", NoFormat, "attribute /format: missing"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Hdf5ValidationTest, NonHdf5FileIsNamed) {
  const auto dir = ScratchDir();
  WriteText(dir / "in.h5", "this is not hdf5\n");
  std::string output;
  EXPECT_NE(RunCommand(std::string(SDHCAL_BINARY) + " convert --input=" +
                           (dir / "in.h5").string() + " --output=" + (dir / "o.csv").string(),
                       &output),
            0);
  EXPECT_NE(output.find("in.h5: not an HDF5 file"), std::string::npos) << output;
  EXPECT_EQ(ListDir(dir), std::vector<std::string>{"in.h5"});
}

}  // namespace
}  // namespace sdhcal
