// The bad-input matrix (issue 9): every reader, through the command that uses it, on empty,
// header-only, wrong-header, binary, truncated, over-long, overflowing, NaN and negative,
// duplicate and inconsistent inputs. Each case must exit non-zero with a message naming the
// file and the location (line, record, dataset or JSON pointer), leave no output file (nor a
// temporary one), not crash, and end well within the time limit. The hit-file validation
// rules already driven through `convert` in tests/reco/hit_validation_test.cc are not
// repeated here.
#include <gtest/gtest.h>
#include <unistd.h>

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/robustness/bad_case.h"
#include "tests/robustness/robust_files.h"

namespace sdhcal::robust {
namespace {

using testing::WriteText;

std::function<void(const fs::path&)> GoodH5(const std::string& name,
                                            std::function<void(hid_t)> edit = nullptr) {
  return [=](const fs::path& dir) {
    WriteHits(dir / name, SmallEvents(3));
    if (edit) H5Edit(dir / name, edit);
  };
}

std::function<void(const fs::path&)> GoodSlcio(const std::string& name, int events,
                                               std::function<void(std::string*)> edit = nullptr) {
  return [=](const fs::path& dir) {
    WriteHits(dir / name, SmallEvents(events));
    if (!edit) return;
    std::string bytes = testing::ReadText(dir / name);
    edit(&bytes);
    WriteText(dir / name, bytes);
  };
}

const std::string kReco = "reco --input={d}/in.csv --features={d}/f.csv --tracks={d}/t.csv";
const std::string kRecoH5 = "reco --input={d}/in.h5 --features={d}/f.csv --tracks={d}/t.csv";
const std::string kRecoSlcio =
    "reco --input={d}/in.slcio --features={d}/f.csv --tracks={d}/t.csv";
const std::string kCalibrate =
    "calibrate --features={d}/in.csv --method=standard --output={d}/c.json";
const std::string kStart =
    "calibrate --features={d}/good.csv --method=standard --start={d}/c.json "
    "--output={d}/out.json";
const std::string kEvaluate =
    "evaluate --input={d}/hits.csv --truth={d}/truth.csv --output={d}/eval.json";
const std::string kFlagfile =
    "reco --input={d}/in.csv --features={d}/f.csv --flagfile={d}/f.flags";

std::string Hits(const std::string& rows, const std::string& meta = "# run=1\n") {
  return meta + kHitsHeader + rows;
}

std::string Truth(const std::string& rows) { return std::string(kTruthCsvHeader) + "\n" + rows; }
const std::string kSegmentRow = "1,0,0,211,1,0,0,0,0,0,10,0,3\n";

// The valid constants of `model` (a good features file beside them), edited as text.
std::function<void(const fs::path&)> Constants(
    std::function<void(std::string*)> edit = nullptr,
    calib::EnergyModel model = calib::EnergyModel::kStandard) {
  return [=](const fs::path& dir) {
    std::string text = ConstantsText(model);
    if (edit) edit(&text);
    WriteText(dir / "good.csv", GoodFeaturesCsv());
    WriteText(dir / "c.json", text);
  };
}

// Replaces the value after `"key": ` (up to the next ',' or newline) by `value`.
std::function<void(std::string*)> SetValue(const std::string& key, const std::string& value) {
  return [=](std::string* text) {
    const size_t p = text->find("\"" + key + "\": ");
    ASSERT_NE(p, std::string::npos) << key;
    const size_t b = p + key.size() + 4;
    text->replace(b, text->find_first_of(",\n", b) - b, value);
  };
}

// Removes parameter `name` from the JSON.
std::function<void(std::string*)> EraseParameter(const std::string& name) {
  return [=](std::string* text) {
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(*text);
    ASSERT_EQ(j["parameters"].erase(name), 1u);
    *text = j.dump(2);
  };
}

// Hits with the truth column, for `evaluate`.
std::function<void(const fs::path&)> EvaluateInputs(const std::string& truth) {
  return [=](const fs::path& dir) {
    WriteText(dir / "hits.csv", "# run=1\nevent,i,j,k,threshold,segment\n0,1,2,3,1,0\n");
    WriteText(dir / "truth.csv", truth);
  };
}

std::vector<BadCase> Cases() {
  const std::string long_field(1536 * 1024, '1');
  std::vector<BadCase> c;
  // ---- hits CSV, through reco
  c.push_back({"HitsCsvEmpty", Text("in.csv", ""), kReco, "in.csv", "empty file"});
  c.push_back({"HitsCsvHeaderOnly", Text("in.csv", Hits("")), kReco, "in.csv", "no events"});
  c.push_back({"HitsCsvWrongHeader", Text("in.csv", "run,x,y,z\n1,2,3,4\n"), kReco, "in.csv:1",
               "unknown column 'run'"});
  c.push_back({"HitsCsvBinaryJunk", Text("in.csv", BinaryJunk()), kReco, "in.csv:1",
               "unknown column"});
  c.push_back({"HitsCsvTruncatedHeader", Text("in.csv", "# run=1\nevent,i,j"), kReco,
               "in.csv:2", "truncated last line"});
  c.push_back({"HitsCsvLineOver1MB", Text("in.csv", Hits("0,1,2,3," + long_field + "\n")),
               kReco, "in.csv:3", "line longer than"});
  c.push_back({"HitsCsvEventOverflow", Text("in.csv", Hits("18446744073709551616,1,2,3,1\n")),
               kReco, "in.csv:3", "'18446744073709551616' is out of range"});
  c.push_back({"HitsCsvNaN", Text("in.csv", Hits("0,nan,2,3,1\n")), kReco, "in.csv:3",
               "'nan' is not an integer"});
  c.push_back({"HitsCsvNaNEnergy", Text("in.csv", Hits("0,1,2,3,1\n", "# energy_gev=nan\n")),
               kReco, "in.csv: run metadata", "energy_gev=nan is not a finite energy"});
  c.push_back({"HitsCsvNegativeEnergy",
               Text("in.csv", Hits("0,1,2,3,1\n", "# energy_gev=-10\n")), kReco,
               "in.csv: run metadata", "energy_gev=-10 is not a finite energy"});
  c.push_back({"HitsCsvEmptyMetadataValue",
               Text("in.csv", Hits("0,1,2,3,1\n", "# energy_gev=\n")), kReco,
               "in.csv: run metadata", "'energy_gev': '' is not a number"});
  c.push_back({"HitsCsvSecondFileTruncated",
               All({Text("a.csv", Hits("0,1,2,3,1\n1,1,2,3,1\n")),
                    Text("in.csv", Hits("0,1,2,3,1\n1,1,2,3,1\n2,1,2"))}),
               "reco --input={d}/a.csv,{d}/in.csv --features={d}/f.csv", "in.csv:5",
               "truncated last line"});
  // ---- hits HDF5, through reco
  c.push_back({"H5Empty", Text("in.h5", ""), kRecoH5, "in.h5", "not an HDF5 file"});
  c.push_back({"H5Truncated",
               [](const fs::path& d) {
                 WriteHits(d / "in.h5", SmallEvents(3));
                 fs::resize_file(d / "in.h5", fs::file_size(d / "in.h5") / 2);
               },
               kRecoH5, "in.h5", "cannot open as HDF5"});
  c.push_back({"H5DuplicateEvents", GoodH5("in.h5", [](hid_t f) {
                 ReplaceDataset<uint64_t>(f, "/events/event", H5T_STD_U64LE, H5T_NATIVE_UINT64,
                                          {0, 4, 4});
               }),
               kRecoH5, "dataset /events/event entry 2", "event 4 after event 4"});
  c.push_back({"H5OffsetsDecrease", GoodH5("in.h5", [](hid_t f) {
                 ReplaceDataset<uint64_t>(f, "/events/first_hit", H5T_STD_U64LE,
                                          H5T_NATIVE_UINT64, {0, 5, 2, 9});
               }),
               kRecoH5, "dataset /events/first_hit entry 2", "decreases"});
  c.push_back({"H5FirstOffsetNotZero", GoodH5("in.h5", [](hid_t f) {
                 ReplaceDataset<uint64_t>(f, "/events/first_hit", H5T_STD_U64LE,
                                          H5T_NATIVE_UINT64, {1, 3, 6, 9});
               }),
               kRecoH5, "dataset /events/first_hit entry 0", "first offset is 1"});
  c.push_back({"H5SparseHugeEvent", GoodH5("in.h5", [](hid_t f) {
                 for (const char* n : {"/hits/i", "/hits/j", "/hits/k", "/hits/threshold"}) {
                   SparseU8Dataset(f, n, 1ull << 31);
                 }
                 ReplaceDataset<uint64_t>(f, "/events/first_hit", H5T_STD_U64LE,
                                          H5T_NATIVE_UINT64, {0, 1ull << 31, 1ull << 31,
                                                              1ull << 31});
               }),
               kRecoH5, "dataset /events/first_hit entry 1", "more than the 442368 pads"});
  c.push_back({"H5MisTypedEvents", GoodH5("in.h5", [](hid_t f) {
                 ReplaceDataset<int32_t>(f, "/events/event", H5T_STD_I32LE, H5T_NATIVE_INT32,
                                         {0, 1, 2});
               }),
               kRecoH5, "dataset /events/event", "wrong type: expected uint64"});
  c.push_back({"H5MissingEventsGroup",
               GoodH5("in.h5", [](hid_t f) { H5Ldelete(f, "/events", H5P_DEFAULT); }),
               kRecoH5, "dataset /events/event", "missing"});
  c.push_back({"H5BadRunAttribute",
               GoodH5("in.h5", [](hid_t f) { StringAttribute(f, "run", "12abc"); }), kRecoH5,
               "in.h5: attribute /run", "'12abc' is not an integer"});
  c.push_back({"H5NaNEnergyAttribute",
               GoodH5("in.h5", [](hid_t f) { StringAttribute(f, "energy_gev", "nan"); }),
               kRecoH5, "in.h5: run metadata", "energy_gev=nan"});
  c.push_back({"H5ArrayAttribute", GoodH5("in.h5", [](hid_t f) {
                 // Before the fix this overflowed the one-value buffer of the reader.
                 H5Adelete(f, "run");
                 hsize_t n = 64;
                 const long long v[64] = {};
                 const hid_t s = H5Screate_simple(1, &n, nullptr);
                 const hid_t a = H5Acreate2(f, "run", H5T_STD_I64LE, s, H5P_DEFAULT, H5P_DEFAULT);
                 H5Awrite(a, H5T_NATIVE_LLONG, v);
                 H5Aclose(a);
                 H5Sclose(s);
               }),
               kRecoH5, "in.h5: attribute /run", "has 64 values, expected one"});
  c.push_back({"H5WrongVersion", GoodH5("in.h5", [](hid_t f) {
                 H5Adelete(f, "version");
                 const int v = 99;
                 const hid_t s = H5Screate(H5S_SCALAR);
                 const hid_t a =
                     H5Acreate2(f, "version", H5T_STD_I32LE, s, H5P_DEFAULT, H5P_DEFAULT);
                 H5Awrite(a, H5T_NATIVE_INT, &v);
                 H5Aclose(a);
                 H5Sclose(s);
               }),
               kRecoH5, "in.h5: attribute /version", "unsupported version '99'"});
  c.push_back({"H5HeaderOnly", [](const fs::path& d) { WriteHits(d / "in.h5", {}); }, kRecoH5,
               "in.h5", "no events"});
  // ---- hits .slcio, through reco
  c.push_back({"SlcioEmpty", Text("in.slcio", ""), kRecoSlcio, "in.slcio",
               "empty file: no SIO record"});
  c.push_back({"SlcioBinaryJunk", Text("in.slcio", BinaryJunk()), kRecoSlcio,
               "in.slcio: record 0 at byte 0", "bad record marker"});
  c.push_back({"SlcioTruncated",
               GoodSlcio("in.slcio", 3, [](std::string* b) { b->resize(b->size() / 2); }),
               kRecoSlcio, "in.slcio: record ", "truncated record"});
  c.push_back({"SlcioRunHeaderOnly", GoodSlcio("in.slcio", 0), kRecoSlcio, "in.slcio",
               "no events"});
  c.push_back({"SlcioMissingCollection", GoodSlcio("in.slcio", 2),
               kRecoSlcio + " --lcio_collection=HCALBarrel", "in.slcio: record 2 (LCEvent)",
               "has no collection 'HCALBarrel'"});
  c.push_back({"SlcioImpossibleInflateLength", GoodSlcio("in.slcio", 2, [](std::string* b) {
                 // Record 0 (LCRunHeader): uncompressed length := 0x3fffffff.
                 (*b)[16] = 0x3f;
                 (*b)[17] = (*b)[18] = (*b)[19] = '\xff';
               }),
               kRecoSlcio, "in.slcio: record 0 (LCRunHeader) at byte 0", "cannot come from"});
  // ---- features CSV, through calibrate
  c.push_back({"FeaturesEmpty", Text("in.csv", ""), kCalibrate, "in.csv", "no header line"});
  c.push_back({"FeaturesWrongHeader", Text("in.csv", "run,event,nhit\n7,0,5\n"), kCalibrate,
               "in.csv:1", "header has 3 columns"});
  c.push_back({"FeaturesBinaryJunk", Text("in.csv", BinaryJunk()), kCalibrate, "in.csv:",
               "columns"});
  c.push_back({"FeaturesTruncated",
               Text("in.csv", GoodFeaturesCsv(3) + "7,3,pi-,10,100,60,3"), kCalibrate,
               "in.csv:5", "truncated last line"});
  c.push_back({"FeaturesLineOver1MB",
               Text("in.csv", kFeaturesHeader + "7,0,pi-," + long_field + "\n"), kCalibrate,
               "in.csv:2", "line longer than"});
  c.push_back({"FeaturesNaNEnergy",
               Text("in.csv", kFeaturesHeader + "7,0,pi-,nan,100,60,30,10,0,0,0,0,1,5\n"),
               kCalibrate, "in.csv:2", "column 'energy_gev': must be finite"});
  c.push_back({"FeaturesNegativeCount",
               Text("in.csv", kFeaturesHeader + "7,0,pi-,10,-100,60,30,10,0,0,0,0,1,5\n"),
               kCalibrate, "in.csv:2", "column 'nhit': must be >= 0"});
  c.push_back({"FeaturesOverflow",
               Text("in.csv", kFeaturesHeader +
                                  "7,0,pi-,10,99999999999999999999,60,30,10,0,0,0,0,1,5\n"),
               kCalibrate, "in.csv:2", "column 'nhit': out of the 64-bit range"});
  c.push_back({"FeaturesInconsistentCounts",
               Text("in.csv", kFeaturesHeader + "7,0,pi-,10,100,60,30,11,0,0,0,0,1,5\n"),
               kCalibrate, "in.csv:2", "n1+n2+n3 = 101 but nhit = 100"});
  // ---- constants JSON, through calibrate --start
  c.push_back({"ConstantsEmpty", Constants([](std::string* t) { t->clear(); }), kStart,
               "c.json:1", "invalid JSON"});
  c.push_back({"ConstantsBinaryJunk", Constants([](std::string* t) { *t = BinaryJunk(); }),
               kStart, "c.json:1", "invalid JSON"});
  c.push_back({"ConstantsTruncated",
               Constants([](std::string* t) { t->resize(t->size() / 2); }), kStart, "c.json:",
               "invalid JSON"});
  c.push_back({"ConstantsMissingParameter", Constants(EraseParameter("beta2")), kStart,
               "c.json: /parameters/beta2", "missing"});
  c.push_back({"ConstantsWrongModel", Constants(nullptr, calib::EnergyModel::kHtWeighted),
               kStart, "c.json", "is for the ht model"});
  c.push_back({"ConstantsOverflow", Constants(SetValue("chi2", "1e999")), kStart, "c.json:",
               "invalid JSON: number overflow parsing '1e999'"});
  c.push_back({"ConstantsNegativeError", Constants(SetValue("error", "-1")), kStart,
               "c.json: /parameters/alpha0/error", "must be >= 0"});
  c.push_back({"ConstantsCovarianceShort", Constants([](std::string* t) {
                 nlohmann::ordered_json j = nlohmann::ordered_json::parse(*t);
                 j["covariance"].erase(8);
                 *t = j.dump(2);
               }),
               kStart, "c.json: /covariance", "expected 9 rows"});
  c.push_back({"ConstantsDeepNesting",
               Constants([](std::string* t) { *t = std::string(200000, '['); }), kStart,
               "c.json:", "invalid JSON"});
  c.push_back({"ConstantsHugeFile",
               [](const fs::path& d) {
                 Constants()(d);
                 fs::resize_file(d / "c.json", 64ull << 20);  // sparse: 64 MiB of zeros
               },
               kStart, "c.json", "far larger than a constants file"});
  // ---- truth CSV, through evaluate
  c.push_back({"TruthEmpty", EvaluateInputs(""), kEvaluate, "truth.csv:1",
               "missing truth header"});
  c.push_back({"TruthWrongHeader", EvaluateInputs("run,event,segment\n"), kEvaluate,
               "truth.csv:1", "expected truth header"});
  c.push_back({"TruthDuplicateRow", EvaluateInputs(Truth(kSegmentRow + kSegmentRow)),
               kEvaluate, "truth.csv:3", "duplicate row"});
  c.push_back({"TruthNaN", EvaluateInputs(Truth("1,0,0,211,1,nan,0,0,0,0,10,0,3\n")),
               kEvaluate, "truth.csv:2", "x0_cm: bad value 'nan'"});
  c.push_back({"TruthNegativeEnergy", EvaluateInputs(Truth("1,0,0,211,-1,0,0,0,0,0,10,0,3\n")),
               kEvaluate, "truth.csv:2", "energy_gev: bad value '-1'"});
  c.push_back({"TruthTruncated", EvaluateInputs(Truth("1,0,0,211,1,0,0,0,0,0,10,0")),
               kEvaluate, "truth.csv:2", "truncated last line"});
  c.push_back({"EvaluateHitsWithoutSegment",
               All({Text("hits.csv", Hits("0,1,2,3,1\n")), Text("truth.csv", Truth(kSegmentRow))}),
               kEvaluate, "hits.csv", "no per-hit 'segment' truth column"});
  // ---- flagfiles
  const auto good_hits = Text("in.csv", Hits("0,1,2,3,1\n"));
  c.push_back({"FlagfileMissing", good_hits, kFlagfile, "f.flags", "cannot open flagfile"});
  c.push_back({"FlagfileUnknownFlag",
               All({good_hits, Text("f.flags", "# reco settings\n--particle=pi-\n")}), kFlagfile,
               "f.flags:2", "unknown flag --particle for 'sdhcal reco'"});
  c.push_back({"FlagfileBadValue", All({good_hits, Text("f.flags", "--threads=abc\n")}),
               kFlagfile, "f.flags:1", "bad value 'abc' for --threads"});
  c.push_back({"FlagfileOverflow",
               All({good_hits, Text("f.flags", "--ht_min_votes=99999999999999999999\n")}),
               kFlagfile, "f.flags:1", "bad value"});
  c.push_back({"FlagfileNoDashes", All({good_hits, Text("f.flags", "ht_min_votes=7\n")}),
               kFlagfile, "f.flags:1", "expected --name=value"});
  c.push_back({"FlagfileIncludesItself",
               [=](const fs::path& d) {
                 good_hits(d);
                 WriteText(d / "f.flags", "--flagfile=" + (d / "f.flags").string() + "\n");
               },
               kFlagfile, "f.flags", "includes itself"});
  c.push_back({"FlagfileBinaryJunk", All({good_hits, Text("f.flags", BinaryJunk())}),
               kFlagfile, "f.flags:1", "expected --name=value"});
  return c;
}

class BadInputTest : public ::testing::TestWithParam<BadCase> {};

// The promise of tests/robustness/bad_case.h, as for the round-two matrix: also one printable
// line of bounded length.
TEST_P(BadInputTest, FailsCleanlyWithALocatedMessage) { ExpectFailsCleanly(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Matrix, BadInputTest, ::testing::ValuesIn(Cases()),
                         [](const auto& info) { return info.param.name; });

TEST(BadInputTest, MatrixHasAtLeastThirtyCases) { EXPECT_GE(Cases().size(), 30u); }

}  // namespace
}  // namespace sdhcal::robust
