// `sdhcal convert --out_of_geometry=drop` through the command line, for every reader: a .csv
// and an .h5 made here, the two Geant4 reference files (.slcio, HCALEndcap) and a raw DAQ
// readout. Each conversion must succeed, print the count of dropped hits once, record it in
// the output's metadata (out_of_geometry_dropped), and keep exactly the hits inside the
// geometry. Issue 29: every such conversion failed with "X: is given twice as an input"
// (the counting pass re-opened the input after the duplicate-input check had registered
// it), and no test ran the command. The duplicate check itself must keep refusing a file
// listed twice.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "tests/test_files.h"
#include "tests/tools/cli_helpers.h"

namespace sdhcal::testing {
namespace {

namespace fs = std::filesystem;

const std::string kShared = SDHCAL_SHARED_DATA;
const std::string kReference = kShared + "/reference-sim/";
const std::string kRaw = kShared + "/raw-daq/";
const std::string kRun726353 = kRaw + "SPS_Dec2014_DHCAL_726353_I0_0_1event.slcio";
const std::string kGeometry2014 = "--raw_geometry=" + kRaw + "dif_geometry_2014-12.csv";

// The default geometry (core/geometry.h): 96 x 96 pads, 48 layers.
constexpr int kPads = 96;
constexpr int kLayers = 48;

size_t Occurrences(const std::string& text, const std::string& part) {
  size_t n = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

// What convert prints for `path` under drop.
std::string DroppedLine(const std::string& path, uint64_t n) {
  return "sdhcal convert: " + path + ": " + std::to_string(n) +
         " hits outside the geometry dropped (--out_of_geometry=drop)";
}

// The `# key=value` lines of a hits CSV.
std::map<std::string, std::string> CsvMetadata(const std::string& csv) {
  std::map<std::string, std::string> out;
  for (const std::string& line : Lines(csv)) {
    if (line.empty() || line[0] != '#') break;
    const size_t eq = line.find('=');
    if (eq != std::string::npos) out[line.substr(2, eq - 2)] = line.substr(eq + 1);
  }
  return out;
}

// The data rows of a hits CSV (with `header`), in file order. Raw readouts carry the event
// time (docs/FORMAT.md, "Event time"): kTimedHeader.
constexpr const char* kTimedHeader = "event,i,j,k,threshold,time_ns";
std::vector<std::string> CsvRows(const std::string& csv,
                                 const std::string& header_line = "event,i,j,k,threshold") {
  std::vector<std::string> rows;
  bool header = true;
  for (const std::string& line : Lines(csv)) {
    if (!line.empty() && line[0] == '#') continue;
    if (header) {
      EXPECT_EQ(line, header_line);
      header = false;
      continue;
    }
    rows.push_back(line);
  }
  return rows;
}

class ConvertDropTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = ScratchDir(); }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  std::string At(const std::string& name) const { return (dir_ / name).string(); }

  // The text of a hits file of any format: CSV as it is, .h5 and .slcio through a plain
  // conversion to CSV (no drop: nothing left outside the geometry; the metadata is copied).
  std::string AsCsv(const std::string& path) {
    if (path.ends_with(".csv")) return ReadText(path);
    const std::string csv = path + ".csv";
    const CliRun r = Sdhcal("convert --input=" + path + " --output=" + csv);
    EXPECT_EQ(r.code, 0) << r.output;
    return ReadText(csv);
  }

  // Converts `input` with --out_of_geometry=drop to `output` and checks what every format
  // must give: exit 0, the count printed once, the count and the policy in the metadata.
  // Returns the output as CSV text.
  std::string ConvertDropping(const std::string& input, const std::string& flags,
                              const std::string& output, uint64_t dropped) {
    const CliRun r = Sdhcal("convert --out_of_geometry=drop " + flags + " --input=" + input +
                            " --output=" + output);
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_EQ(Occurrences(r.output, DroppedLine(input, dropped)), 1u) << r.output;
    const std::string csv = AsCsv(output);
    const std::map<std::string, std::string> metadata = CsvMetadata(csv);
    EXPECT_EQ(metadata.count("out_of_geometry") ? metadata.at("out_of_geometry") : "", "drop")
        << output;
    EXPECT_EQ(metadata.count("out_of_geometry_dropped") ? metadata.at("out_of_geometry_dropped")
                                                        : "",
              std::to_string(dropped))
        << output;
    return csv;
  }

  fs::path dir_;
};

// A hits CSV of 40 events with hits beyond every edge (i, j >= 96, k >= 48) and one event
// whose hits are all outside. Fills the rows inside the geometry and the count outside,
// computed here from the pads, not by the reader.
struct MadeFile {
  std::string text;
  std::vector<std::string> inside;
  uint64_t outside = 0;
};

MadeFile MakeHits() {
  MadeFile f;
  f.text = "# run=7\n# particle=pi-\nevent,i,j,k,threshold\n";
  const auto add = [&f](int event, int i, int j, int k, int threshold) {
    const std::string row = std::to_string(event) + "," + std::to_string(i) + "," +
                            std::to_string(j) + "," + std::to_string(k) + "," +
                            std::to_string(threshold);
    f.text += row + "\n";
    if (i < kPads && j < kPads && k < kLayers) {
      f.inside.push_back(row);
    } else {
      ++f.outside;
    }
  };
  for (int e = 0; e < 40; ++e) {
    // 1 to 8 hits, on distinct layers (k differs by 5 from hit to hit), so no pad twice.
    for (int h = 0; h <= e % 8; ++h) {
      add(e, (13 * e + 29 * h) % 110, (7 * e + 31 * h) % 100, (e + 5 * h) % 52, 1 + (e + h) % 3);
    }
  }
  add(40, 100, 100, 50, 2);  // an event with nothing inside
  add(40, 96, 0, 0, 1);
  add(41, 95, 95, 47, 3);  // the last pad inside
  return f;
}

// The wider geometry that holds every pad of MakeHits (to write it as .h5).
const char kWide[] = "--pads_x=112 --pads_y=112 --layers=56";

TEST_F(ConvertDropTest, CsvInputToEveryOutputFormat) {
  const MadeFile made = MakeHits();
  ASSERT_GT(made.outside, 10u);
  ASSERT_GT(made.inside.size(), 50u);
  const std::string input = At("made.csv");
  WriteText(input, made.text);
  // Without the flag the file is refused: the hits outside are really outside.
  const CliRun refused = Sdhcal("convert --input=" + input + " --output=" + At("refused.h5"));
  EXPECT_NE(refused.code, 0);
  EXPECT_NE(refused.output.find("--out_of_geometry=drop"), std::string::npos) << refused.output;
  for (const char* ext : {".csv", ".h5", ".slcio"}) {
    SCOPED_TRACE(ext);
    const std::string csv = ConvertDropping(input, "", At(std::string("out") + ext), made.outside);
    EXPECT_EQ(CsvRows(csv), made.inside);
    const std::map<std::string, std::string> metadata = CsvMetadata(csv);
    EXPECT_EQ(metadata.count("run") ? metadata.at("run") : "", "7");  // the input's, kept
  }
}

TEST_F(ConvertDropTest, Hdf5Input) {
  const MadeFile made = MakeHits();
  WriteText(At("made.csv"), made.text);
  const std::string input = At("made.h5");
  const CliRun r = Sdhcal(std::string("convert ") + kWide + " --input=" + At("made.csv") +
                          " --output=" + input);
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* ext : {".csv", ".h5"}) {
    SCOPED_TRACE(ext);
    const std::string csv = ConvertDropping(input, "", At(std::string("out") + ext), made.outside);
    EXPECT_EQ(CsvRows(csv), made.inside);
  }
}

// The data README (reference-sim/README.md): 96 990 and 184 117 hits, of which 2 and 7 lie
// just outside the 96 x 96 pads. The rows written plus the count must give the file's hits.
TEST_F(ConvertDropTest, ReferenceLcioFiles) {
  struct Reference {
    const char* file;
    const char* output;
    uint64_t hits, outside;
  };
  for (const Reference& ref : {Reference{"pim5evt1000.slcio", "pim5.csv", 96990, 2},
                               Reference{"pim10evt1000.slcio", "pim10.h5", 184117, 7}}) {
    SCOPED_TRACE(ref.file);
    const std::string input = kReference + ref.file;
    const std::string csv =
        ConvertDropping(input, "--lcio_collection=HCALEndcap", At(ref.output), ref.outside);
    const std::vector<std::string> rows = CsvRows(csv);
    EXPECT_EQ(rows.size(), ref.hits - ref.outside);
    // Every row kept is inside the geometry.
    size_t outside_kept = 0;
    for (const std::string& row : rows) {
      const std::vector<std::string> c = Cells(row);
      ASSERT_EQ(c.size(), 5u) << row;
      outside_kept +=
          std::stoi(c[1]) >= kPads || std::stoi(c[2]) >= kPads || std::stoi(c[3]) >= kLayers;
    }
    EXPECT_EQ(outside_kept, 0u);
  }
}

// Run 726353 has 55 plates: with 48 layers (given: its table alone gives 55), the hits of
// plates 49-55 are outside (1211 hits under the default Trivent builder, as rawdump counts
// them). The count is of the decoded hits, so a pad read twice in one event (merged into one
// hit) counts twice: it is above the 1196 pads at k >= 48 of the 55-layer conversion. The hits
// kept must be exactly that conversion's hits at k < 48.
TEST_F(ConvertDropTest, RawReadout) {
  constexpr uint64_t kOutside = 1211;
  const std::string csv =
      ConvertDropping(kRun726353, kGeometry2014 + " --layers=48", At("run726353.csv"), kOutside);
  const CliRun wide = Sdhcal("convert " + kGeometry2014 + " --input=" + kRun726353 +
                             " --output=" + At("run726353_55.csv"));
  ASSERT_EQ(wide.code, 0) << wide.output;
  std::vector<std::string> inside;
  uint64_t pads_outside = 0;
  for (const std::string& row : CsvRows(ReadText(At("run726353_55.csv")), kTimedHeader)) {
    if (std::stoi(Cells(row)[3]) < kLayers) {
      inside.push_back(row);
    } else {
      ++pads_outside;
    }
  }
  EXPECT_EQ(pads_outside, 1196u);
  EXPECT_GE(kOutside, pads_outside);
  EXPECT_EQ(CsvRows(csv, kTimedHeader), inside);
  EXPECT_EQ(inside.size(), 7471u);  // rawdump's "hits in events" with 48 layers
  // rawdump counts the same hits (it always drops and counts).
  const CliRun dump = Sdhcal("rawdump --layers=48 --input=" + kRun726353 + " " + kGeometry2014);
  ASSERT_EQ(dump.code, 0) << dump.output;
  EXPECT_NE(dump.output.find("  outside the geometry " + std::to_string(kOutside) + " hits"),
            std::string::npos)
      << dump.output;
}

// Every raw reader of a command reads the DIF tables again: two raw runs of one period in one
// command share them (they were refused as "given twice"), and a table is still protected
// from being overwritten by an output.
TEST_F(ConvertDropTest, RawRunsShareTheirTables) {
  const std::string copy = At("copy.slcio");
  cli_fs::copy_file(kRun726353, copy);
  // A copy holds the same (run, event) numbers, which reco refuses (issue 35): shard 1 of 3
  // reads the second third of the 2922 events, the end of the run and the start of the copy,
  // so both readers open the tables and no event number is read twice.
  CliRun r = Sdhcal("reco " + kGeometry2014 + " --out_of_geometry=drop --input=" + kRun726353 +
                    "," + copy + " --shard=1/3 --features=" + At("f.csv"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("974 events read = 974 reconstructed"), std::string::npos) << r.output;
  const std::string table = At("table.csv");
  cli_fs::copy_file(kShared + "/raw-daq/dif_geometry_2014-12.csv", table);
  r = Sdhcal("convert --raw_geometry=" + table + " --raw_pad_map=" + kShared +
             "/raw-daq/hr2_pad_map.csv --raw_asic_shift=" + kShared +
             "/raw-daq/asic_shift.csv --input=" + kRun726353 + " --output=" + table);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("an output must not overwrite an input"), std::string::npos) << r.output;
}

// Forgetting the counting pass's input must not let a file listed twice through: it would be
// counted twice.
TEST_F(ConvertDropTest, AFileGivenTwiceIsStillRefused) {
  // Only hits inside: without --out_of_geometry=drop the reading must not stop at one.
  std::string text = "# run=7\nevent,i,j,k,threshold\n";
  for (const std::string& row : MakeHits().inside) text += row + "\n";
  const std::string a = At("a.csv");
  WriteText(a, text);
  const std::string twice = a + ": is given twice as an input";
  for (const std::string& flags : {std::string(), std::string("--out_of_geometry=drop")}) {
    SCOPED_TRACE(flags);
    const std::string features = At("f.csv");
    const CliRun r = Sdhcal("reco --threads=2 " + flags + " --input=" + a + "," + a +
                            " --features=" + features);
    EXPECT_NE(r.code, 0) << r.output;
    EXPECT_NE(r.output.find(twice), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(features));
  }
  // Under another name too.
  const std::string other = (dir_ / "." / "a.csv").string();
  const CliRun r = Sdhcal("effmap --out_of_geometry=drop --input=" + a + "," + other +
                          " --output_dir=" + At("effmap"));
  EXPECT_NE(r.code, 0) << r.output;
  EXPECT_NE(r.output.find(other + ": is given twice as an input (also as " + a + ")"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(At("effmap")));
}

}  // namespace
}  // namespace sdhcal::testing
