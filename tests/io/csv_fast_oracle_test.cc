// The fast hits CSV reader against the plain one it replaced (issue 18): on simulated showers
// and on randomly mutated lines, both must give the same events, hits, metadata and drop
// count, or the same error message. Also the SSSE3 row parser of io/csv_fast_row.h against a
// plain one. Every seed is fixed.
#include <gtest/gtest.h>

#include <charconv>
#include <random>
#include <string>

#include "io/csv_fast_row.h"
#include "io/csv_hits.h"
#include "io/input_error.h"
#include "sim/simulator.h"
#include "tests/io/csv_hits_reference.h"
#include "tests/test_files.h"

namespace sdhcal {
namespace {

using testing::ScratchDir;
using testing::WriteText;

// Everything a reader gives for the file: header, events, hits, then the end or the error.
std::string Outcome(HitReader* reader) {
  std::string out = "segment=" + std::to_string(reader->has_segment()) + "\n";
  for (const auto& [k, v] : reader->metadata().entries()) out += k + "=" + v + "\n";
  Event event;
  try {
    while (reader->Next(&event)) {
      out += "event " + std::to_string(event.run) + "/" + std::to_string(event.event) + ":";
      for (const Hit& h : event.hits) {
        for (const int v : {int{h.i}, int{h.j}, int{h.k}, int{h.threshold}, int{h.segment}}) {
          out += ' ';  // appended piece by piece: GCC 12 warns (-Wrestrict) on "a" + string
          out += std::to_string(v);
        }
      }
      out += "\n";
    }
    out += "end";
  } catch (const InputError& e) {
    out += std::string("InputError: ") + e.what();
  }
  return out + ", dropped " + std::to_string(reader->dropped_out_of_geometry());
}

std::string OutcomeOf(const std::string& path, bool fast, OutOfGeometry policy) {
  const Geometry geometry;
  try {
    auto reader = fast ? OpenCsvHitReader(path, geometry, policy)
                       : OpenCsvHitReaderReference(path, geometry, policy);
    return Outcome(reader.get());
  } catch (const InputError& e) {
    return std::string("InputError on opening: ") + e.what();
  }
}

// Both readers, both policies; the text is named on failure.
void ExpectSameOutcome(const std::string& path, const std::string& text) {
  for (const OutOfGeometry policy : {OutOfGeometry::kError, OutOfGeometry::kDrop}) {
    const std::string reference = OutcomeOf(path, false, policy);
    const std::string fast = OutcomeOf(path, true, policy);
    if (fast != reference) {
      ADD_FAILURE() << "policy " << OutOfGeometryName(policy)
                    << ", input (first 600 bytes): " << Printable(text.substr(0, 600))
                    << "\nreference: "
                    << reference.substr(reference.size() > 600 ? reference.size() - 600 : 0)
                    << "\nfast: " << fast.substr(fast.size() > 600 ? fast.size() - 600 : 0);
      return;
    }
  }
}

// `events` simulated showers as `sdhcal simulate` writes them.
std::string SimulatedCsv(const std::string& path, const std::string& particle, double energy,
                         int events, uint64_t first_event, bool with_segment) {
  SimConfig config;
  config.beam.particle = particle;
  config.beam.energy_gev = energy;
  config.seed = 7;
  const Simulator sim(config, Geometry());
  RunMetadata meta;
  meta.Set("run", "1");
  meta.Set("particle", particle);
  auto writer = CreateCsvHitWriter(path, meta, with_segment);
  SimEvent ev;
  for (int n = 0; n < events; ++n) {
    sim.Generate(first_event + n, &ev);
    writer->Write(ev.event);
  }
  writer->Close();
  return testing::ReadText(path);
}

std::string WithCrlf(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '\n') out += '\r';
    out += c;
  }
  return out;
}

// What csv_fast::ParseFields must take, written plainly: the line up to its first newline
// within the window, ended by "\r\n" when `crlf`, n comma-separated fields, the first n − 1
// of 1 or 2 digits, the last of 1 … 4 bytes, digits led by an optional '-' when
// `signed_last`; the values as std::from_chars reads them. Returns the bytes with the
// newline, or 0.
size_t ParseFieldsPlain(const char* q, int n, bool signed_last, bool crlf, int64_t* v) {
  const std::string_view window(q, csv_fast::kWindow);
  const size_t stop = window.find('\n');
  if (stop == std::string_view::npos) return 0;
  std::string_view line = window.substr(0, stop);
  if (crlf) {
    if (line.empty() || line.back() != '\r') return 0;
    line.remove_suffix(1);
  }
  for (int f = 0; f < n; ++f) {
    const size_t comma = f < n - 1 ? line.find(',') : line.size();
    if (comma == std::string_view::npos) return 0;
    std::string_view field = line.substr(0, comma);
    const bool last = f == n - 1;
    if (field.size() > (last ? 4u : 2u)) return 0;
    if (last && signed_last && !field.empty() && field[0] == '-') field.remove_prefix(1);
    if (field.empty()) return 0;
    for (const char c : field) {
      if (c < '0' || c > '9') return 0;
    }
    const std::string_view text = line.substr(0, comma);
    if (std::from_chars(text.data(), text.data() + text.size(), v[f]).ptr != text.end()) return 0;
    line.remove_prefix(last ? comma : comma + 1);
  }
  return stop + 1;
}

#if SDHCAL_CSV_FAST
size_t ParseFieldsFast(const char* q, bool segment, bool crlf, int64_t* v) {
  using csv_fast::ParseFields;
  using csv_fast::ShapesOf;
  if (segment) {
    return crlf ? ParseFields<5, true, true>(q, ShapesOf<5>(), v)
                : ParseFields<5, true, false>(q, ShapesOf<5>(), v);
  }
  return crlf ? ParseFields<4, false, true>(q, ShapesOf<4>(), v)
              : ParseFields<4, false, false>(q, ShapesOf<4>(), v);
}
#endif

// The SSSE3 row parser against the plain one on windows that are mostly digits and commas,
// as real rows are, with every other kind of byte mixed in.
TEST(CsvFastOracle, ParseFieldsTakesExactlyTheWritersShapes) {
  if (!csv_fast::Available()) GTEST_SKIP() << "no SSSE3: the reader has no fast path here";
#if SDHCAL_CSV_FAST
  std::mt19937_64 rng(18);
  const std::string alphabet = "0123456789,,,,---\n\r \t+a#\x80\xff";
  char window[csv_fast::kWindow];
  long taken[2][2] = {};
  for (int n = 0; n < 400000; ++n) {
    // A row of 3 … 6 fields of 0 … 5 digits, some led by '-', some ended by "\r\n", then
    // any bytes; in half of them one byte changed to any other.
    std::string row;
    const int fields = 3 + static_cast<int>(rng() % 4);
    for (int f = 0; f < fields; ++f) {
      if (f > 0) row += ',';
      if (rng() % 6 == 0) row += '-';
      const int digits = rng() % 3 == 0 ? static_cast<int>(rng() % 6) : 1 + f / 4 + rng() % 2;
      for (int d = 0; d < digits; ++d) row += static_cast<char>('0' + rng() % 10);
    }
    row += rng() % 4 == 0 ? "\r\n" : "\n";
    while (row.size() < sizeof window) row += alphabet[rng() % alphabet.size()];
    if (n % 2 == 0) row[rng() % sizeof window] = alphabet[rng() % alphabet.size()];
    std::copy_n(row.begin(), sizeof window, window);
    for (const bool segment : {true, false}) {
      for (const bool crlf : {false, true}) {
        const int fields = segment ? 5 : 4;
        int64_t fast[5] = {}, plain[5] = {};
        const size_t got = ParseFieldsFast(window, segment, crlf, fast);
        const size_t expected = ParseFieldsPlain(window, fields, segment, crlf, plain);
        ASSERT_EQ(got, expected) << Printable(std::string_view(window, sizeof window)) << " crlf "
                                 << crlf;
        taken[segment][crlf] += got != 0;
        for (int f = 0; got != 0 && f < fields; ++f) {
          ASSERT_EQ(fast[f], plain[f]) << Printable(std::string_view(window, sizeof window));
        }
      }
    }
  }
  // Enough of the windows are rows for the comparison to mean something.
  for (const auto& by_ending : taken) {
    for (const long n : by_ending) EXPECT_GT(n, 1000);
  }
#endif
}

TEST(CsvFastOracle, SimulatedShowersReadTheSame) {
  const auto dir = ScratchDir();
  struct Sample {
    const char* particle;
    double energy;
    int events;
    uint64_t first;
  };
  // 80 GeV pions fill several buffers (so rows straddle refills); the large first event
  // numbers make the event text longer than the fast path's 16 bytes.
  for (const Sample s : {Sample{"pi-", 80, 300, 0}, Sample{"e-", 10, 200, 99990},
                         Sample{"mu-", 40, 100, 123456789012345678}}) {
    for (const bool segment : {true, false}) {
      const std::string path = (dir / "sim.csv").string();
      const std::string text = SimulatedCsv(path, s.particle, s.energy, s.events, s.first, segment);
      ExpectSameOutcome(path, text);
      WriteText(path, WithCrlf(text));
      ExpectSameOutcome(path, text);
    }
  }
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  size_t start = 0;
  for (size_t nl; (nl = text.find('\n', start)) != std::string::npos; start = nl + 1) {
    lines.push_back(text.substr(start, nl - start));
  }
  return lines;
}

// Every row the writer wrote takes the fast path, with the values std::from_chars reads: a
// fast path that silently left them to the plain one would pass the tests above, only slower.
TEST(CsvFastOracle, WrittenRowsTakeTheFastPath) {
  if (!csv_fast::Available()) GTEST_SKIP() << "no SSSE3: the reader has no fast path here";
#if SDHCAL_CSV_FAST
  const auto dir = ScratchDir();
  const std::string path = (dir / "rows.csv").string();
  for (const bool segment : {true, false}) {
    std::vector<std::string> lines = Lines(SimulatedCsv(path, "pi-", 80, 20, 0, segment));
    lines.push_back("9,95,95,47,3" + std::string(segment ? ",-1" : ""));
    lines.push_back("9,0,0,0,1" + std::string(segment ? ",9999" : ""));
    for (size_t n = 3; n < lines.size(); ++n) {
      for (const char* newline : {"\n", "\r\n"}) {
        std::string rest = lines[n].substr(lines[n].find(',') + 1) + newline;
        const size_t length = rest.size();
        rest.resize(csv_fast::kWindow, 'x');
        int64_t v[5] = {}, expected[5] = {};
        const size_t got = ParseFieldsFast(rest.data(), segment, newline[0] == '\r', v);
        ASSERT_EQ(got, length) << lines[n];
        const char* p = rest.data();
        for (int f = 0; f < (segment ? 5 : 4); ++f) {
          p = std::from_chars(p, rest.data() + length, expected[f]).ptr + 1;
          ASSERT_EQ(v[f], expected[f]) << lines[n] << " field " << f;
        }
      }
    }
  }
#endif
}

// One random change to one line: the kinds of damage the bad-input matrices check.
std::string Mutate(std::string line, std::mt19937_64& rng) {
  static const char* const kPieces[] = {"-",
                                        "+",
                                        " ",
                                        "\t",
                                        "\r",
                                        ",",
                                        ",,",
                                        "0",
                                        "00",
                                        "-0",
                                        "-1",
                                        "9",
                                        "95",
                                        "96",
                                        "255",
                                        "256",
                                        "1000",
                                        "9999",
                                        "10000",
                                        "99999999",
                                        "2147483647",
                                        "2147483648",
                                        "9223372036854775807",
                                        "9223372036854775808",
                                        "18446744073709551616",
                                        "-9223372036854775809",
                                        "x",
                                        "#",
                                        "\x80",
                                        "1e3",
                                        "0x1"};
  const size_t pos = line.empty() ? 0 : rng() % (line.size() + 1);
  switch (rng() % 7) {
    case 0:  // replace a byte
      if (!line.empty()) line[rng() % line.size()] = "0123456789,-+ \r\tx"[rng() % 17];
      break;
    case 1:  // insert a piece
      line.insert(pos, kPieces[rng() % std::size(kPieces)]);
      break;
    case 2:  // delete a few bytes
      line.erase(pos, 1 + rng() % 3);
      break;
    case 3: {  // replace a whole field with a piece
      size_t start = 0;
      for (size_t f = rng() % 6; f > 0 && start != std::string::npos; --f) {
        start = line.find(',', start);
        if (start != std::string::npos) ++start;
      }
      if (start == std::string::npos) start = line.size();
      const size_t end = std::min(line.find(',', start), line.size());
      line = line.substr(0, start) + kPieces[rng() % std::size(kPieces)] + line.substr(end);
      break;
    }
    case 4:  // a field more or less
      if (rng() % 2) {
        line.push_back(',');
        line += std::to_string(rng() % 100);
      } else if (line.rfind(',') != std::string::npos) {
        line.erase(line.rfind(','));
      }
      break;
    case 5:  // a line of another kind
      line = std::vector<std::string>{
          "", "# key=value", "#", "\r", " ", "event,i,j,k,threshold"}[rng() % 6];
      break;
    default:  // another value in range or just out of it
      line = std::to_string(rng() % 5) + line.substr(std::min(line.find(','), line.size()));
      break;
  }
  return line;
}

std::string Joined(const std::vector<std::string>& lines, bool crlf) {
  std::string out;
  for (const std::string& l : lines) out += l + (crlf ? "\r\n" : "\n");
  return out;
}

TEST(CsvFastOracle, MutatedLinesGiveTheSameResult) {
  const auto dir = ScratchDir();
  const std::string path = (dir / "bad.csv").string();
  std::mt19937_64 rng(2018);
  for (const bool segment : {true, false}) {
    // A few small events, so that every mutation is near the rows that read it.
    const std::vector<std::string> base = Lines(SimulatedCsv(path, "mu-", 40, 3, 5, segment));
    for (int n = 0; n < 2500; ++n) {
      std::vector<std::string> lines = base;
      for (int m = 1 + rng() % 3; m > 0; --m) {
        // The header and metadata lines too, now and then.
        const size_t at = rng() % 8 == 0 ? rng() % 4 : 3 + rng() % (lines.size() - 3);
        if (rng() % 6 == 0) {
          lines.insert(lines.begin() + at, lines[at]);  // the same pad twice
        } else if (rng() % 6 == 0 && at + 1 < lines.size()) {
          std::swap(lines[at], lines[at + 1]);  // rows out of order
        } else {
          lines[at] = Mutate(lines[at], rng);
        }
      }
      std::string text = Joined(lines, rng() % 4 == 0);
      if (rng() % 8 == 0) text.pop_back();  // no newline at the end
      WriteText(path, text);
      ExpectSameOutcome(path, text);
      if (HasFailure()) return;
    }
  }
}

// Damage deep inside a large file: the rows around it straddle the reader's buffer refills.
TEST(CsvFastOracle, MutatedLinesInALargeFile) {
  const auto dir = ScratchDir();
  const std::string path = (dir / "large.csv").string();
  const std::vector<std::string> base = Lines(SimulatedCsv(path, "pi-", 80, 120, 0, true));
  std::mt19937_64 rng(1818);
  for (int n = 0; n < 24; ++n) {
    std::vector<std::string> lines = base;
    const size_t at = 3 + rng() % (lines.size() - 3);
    lines[at] = Mutate(lines[at], rng);
    // A long line now and then, to move every later row against the buffer's edges.
    if (n % 3 == 0) lines.insert(lines.begin() + 2, "# pad=" + std::string(rng() % 5000, 'x'));
    const std::string text = Joined(lines, n % 5 == 0);
    WriteText(path, text);
    ExpectSameOutcome(path, text);
    if (HasFailure()) return;
  }
}

// Column orders other than the writers' take the plain path only, but must still agree.
TEST(CsvFastOracle, OtherColumnOrdersReadTheSame) {
  const auto dir = ScratchDir();
  const std::string path = (dir / "order.csv").string();
  const std::string text =
      "# run=3\nk,j,i,event,threshold\n1,2,3,0,1\n1,2,4,0,2\n2,2,4,1,3\n2,2,4,1,3\n";
  WriteText(path, text);
  ExpectSameOutcome(path, text);
}

}  // namespace
}  // namespace sdhcal
