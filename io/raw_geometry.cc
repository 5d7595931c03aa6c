#include "io/raw_geometry.h"

#include <array>
#include <cctype>
#include <string_view>
#include <vector>

#include "core/printable.h"
#include "io/csv_fields.h"
#include "io/input_error.h"
#include "io/line_reader.h"
#include "io/output_transaction.h"

namespace sdhcal::raw {
namespace {

// The tables are tiny; a longer line is not one of them.
constexpr size_t kMaxTableLineBytes = 4096;

// Reads the data rows of a table with header `header` (after '#' comments and blank lines),
// passing `row` the first `int_fields` fields as integers and all fields as text; `row`
// returns why the row is wrong, or "". The first line is kept in *first_line.
template <typename Row>
void ReadTable(const std::string& path, const char* what, std::string_view header,
               size_t int_fields, Row row, std::string* first_line = nullptr) {
  // Every raw reader of a command reads the tables again (each input file, the counting pass
  // of --out_of_geometry=drop): one table is one input, so its earlier record is replaced
  // rather than refused as "given twice"; it stays recorded, so no output may overwrite it.
  ForgetInput(path);
  LineReader in(path, what, kMaxTableLineBytes);
  std::string_view line;
  bool have_header = false;
  std::vector<std::string_view> names, fields;
  SplitCsvFields(header, &names);
  std::vector<int64_t> values;
  while (in.Next(&line)) {
    if (in.line() == 1 && first_line) *first_line = std::string(line);
    if (line.empty() || line[0] == '#') continue;
    if (!have_header) {
      if (line != header) {
        throw InputError::AtLine(
            path, in.line(),
            "expected the header '" + std::string(header) + "', found '" + Printable(line) + "'");
      }
      have_header = true;
      continue;
    }
    SplitCsvFields(line, &fields);
    if (fields.size() != names.size()) {
      throw InputError::AtLine(path, in.line(),
                               std::to_string(fields.size()) + " fields, the header has " +
                                   std::to_string(names.size()));
    }
    values.assign(int_fields, 0);
    for (size_t f = 0; f < int_fields; ++f) {
      if (!ParseCsvInteger(fields[f], &values[f]) || values[f] < -100000 || values[f] > 100000) {
        throw InputError::AtLine(path, in.line(),
                                 std::string(names[f]) + " '" + Printable(fields[f]) +
                                     "' is not an integer in -100000 … 100000");
      }
    }
    const std::string problem = row(values, fields);
    if (!problem.empty()) throw InputError::AtLine(path, in.line(), problem);
  }
  if (!have_header) throw in.NoHeader(std::string(header));
}

// "pad" after trimming blanks and folding case.
bool LooksLikePad(std::string_view type) {
  const size_t b = type.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return false;
  type = type.substr(b, type.find_last_not_of(" \t\r") + 1 - b);
  if (type.size() != 3) return false;
  for (size_t k = 0; k < 3; ++k) {
    if (std::tolower(static_cast<unsigned char>(type[k])) != "pad"[k]) return false;
  }
  return true;
}

}  // namespace

RawGeometry RawGeometry::Load(const std::string& geometry, const std::string& pad_map,
                              const std::string& asic_shift) {
  RawGeometry g;
  std::array<bool, 64> channel_seen{};
  std::array<int, 64> pad_channel;  // the channel of each of the 8 x 8 pads, or -1
  pad_channel.fill(-1);
  ReadTable(pad_map, "pad map", "channel,map_i,map_j", 3,
            [&](const std::vector<int64_t>& v, const std::vector<std::string_view>&) {
              if (v[0] < 0 || v[0] >= 64) return std::string("channel outside 0-63");
              if (channel_seen[v[0]]) return "channel " + std::to_string(v[0]) + " twice";
              if (v[1] < 0 || v[1] > 7 || v[2] < 0 || v[2] > 7) {
                return std::string("map_i and map_j must be in 0-7 (an ASIC has 8 x 8 pads)");
              }
              // 64 channels on 64 pads: two channels on one pad would merge their hits and
              // leave another pad unread (issue 35).
              int& owner = pad_channel[v[1] * 8 + v[2]];
              if (owner >= 0) {
                return "channel " + std::to_string(v[0]) + ": pad (" + std::to_string(v[1]) +
                       ", " + std::to_string(v[2]) + ") is already channel " +
                       std::to_string(owner) + "'s";
              }
              owner = static_cast<int>(v[0]);
              channel_seen[v[0]] = true;
              g.channels_[v[0]] = {static_cast<int>(v[1]), static_cast<int>(v[2])};
              return std::string();
            });
  for (int c = 0; c < 64; ++c) {
    if (!channel_seen[c]) {
      throw InputError(pad_map + ": channel " + std::to_string(c) + " is missing");
    }
  }
  std::array<bool, 49> asic_seen{};
  ReadTable(asic_shift, "ASIC shift table", "asic,shift_i,shift_j", 3,
            [&](const std::vector<int64_t>& v, const std::vector<std::string_view>&) {
              if (v[0] < 0 || v[0] > 48) return std::string("asic outside 0-48");
              if (asic_seen[v[0]]) return "asic " + std::to_string(v[0]) + " twice";
              if (v[1] < 0 || v[1] > 1000 || v[2] < 0 || v[2] > 24) {
                return std::string(
                    "shift_i must be in 0-1000 and shift_j in 0-24 (J = 32 - "
                    "(map_j + shift_j) + dif_y must stay >= 1)");
              }
              asic_seen[v[0]] = true;
              g.asics_[v[0]] = {static_cast<int>(v[1]), static_cast<int>(v[2])};
              return std::string();
            });
  for (int a = 1; a <= 48; ++a) {
    if (!asic_seen[a]) {
      throw InputError(asic_shift + ": asic " + std::to_string(a) + " is missing");
    }
  }
  std::string first_line;
  ReadTable(
      geometry, "DIF geometry", "dif,k,dif_x,dif_y,type", 4,
      [&](const std::vector<int64_t>& v, const std::vector<std::string_view>& f) {
        if (v[0] < 0 || v[0] > 255) return std::string("dif outside 0-255");
        DifPlacement& d = g.difs_[v[0]];
        if (d.present) return "dif " + std::to_string(v[0]) + " twice";
        if (v[1] < 1 || v[1] > 255) return std::string("k (the plate) outside 1-255");
        if (v[2] < 0 || v[2] > 1000 || v[3] < 0 || v[3] > 1000) {
          return std::string("dif_x and dif_y must be in 0-1000");
        }
        // The type is compared exactly: 'pad' with spaces or in another case ("PAD ") is
        // refused, not read as a DIF of another type (which unmapped it; issue 35).
        if (f[4] != "pad" && LooksLikePad(f[4])) {
          return "type '" + Printable(f[4]) +
                 "' is 'pad' with spaces or in another case: write 'pad' (any other type is "
                 "not read as pads)";
        }
        d = DifPlacement{true, f[4] == "pad", f[4] == "scintillator", static_cast<int>(v[1]),
                         static_cast<int>(v[2]), static_cast<int>(v[3])};
        return std::string();
      },
      &first_line);
  // "# runs=FIRST-LAST" then anything.
  const std::string_view prefix = "# runs=";
  std::string_view rest = first_line;
  const size_t dash = rest.find('-', prefix.size());
  size_t end = rest.find_first_of(" \t(", prefix.size());
  if (end == std::string_view::npos) end = rest.size();
  if (rest.substr(0, prefix.size()) != prefix || dash == std::string_view::npos || dash > end ||
      !ParseCsvInteger(rest.substr(prefix.size(), dash - prefix.size()), &g.first_run_) ||
      !ParseCsvInteger(rest.substr(dash + 1, end - dash - 1), &g.last_run_) ||
      g.first_run_ > g.last_run_) {
    throw InputError::AtLine(
        geometry, 1,
        "expected the run range '# runs=FIRST-LAST', found '" + Printable(first_line) + "'");
  }
  return g;
}

}  // namespace sdhcal::raw
