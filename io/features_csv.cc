// Features CSV (SPEC §7). Strict reader: every malformed or inconsistent row is an InputError
// naming the file, the 1-based line and the column.
#include "io/features_csv.h"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include "core/event.h"
#include "core/provenance.h"
#include "core/geometry.h"
#include "core/printable.h"
#include "io/atomic_file.h"
#include "io/csv_fields.h"
#include "io/input_error.h"
#include "io/line_reader.h"
#include "io/provenance_csv.h"

namespace sdhcal {
namespace {

constexpr size_t kWriteChunkBytes = 1 << 16;  // bytes buffered before each AtomicFile::Write

void AppendInt(std::string& out, int64_t v) {
  char buf[24];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, p);
}

void AppendUint(std::string& out, uint64_t v) {
  char buf[24];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, p);
}

// Parses the fields of one data row; `where` builds the error prefix.
class RowParser {
 public:
  RowParser(const std::string& path, long line, const std::vector<std::string>& header,
            const std::vector<std::string_view>& fields)
      : path_(path), line_(line), header_(header), fields_(fields) {}

  [[noreturn]] void Fail(size_t col, const std::string& reason) const {
    throw InputError::AtLine(path_, line_,
                             "column '" + header_[col] + "': " + reason + " (got '" +
                                 Printable(fields_[col]) + "')");
  }

  template <typename Int>
  Int Integer(size_t col, Int min_value) const {
    const std::string_view f = fields_[col];
    Int v{};
    auto [p, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
    if (!f.empty() && ec == std::errc::result_out_of_range && p == f.data() + f.size()) {
      Fail(col, "out of the 64-bit range");
    }
    if (f.empty() || ec != std::errc() || p != f.data() + f.size()) {
      Fail(col, "expected an integer");
    }
    if (v < min_value) Fail(col, "must be >= " + std::to_string(min_value));
    return v;
  }

  // A per-event count: at most the pads of the largest geometry (no event has more hits).
  // The bound keeps an absurd count (ntracks=1e8) from sizing a consumer's histograms.
  int Count(size_t col) const {
    const int64_t v = Integer<int64_t>(col, 0);
    if (v > kMaxGeometryPads) {
      Fail(col, "more than " + std::to_string(kMaxGeometryPads) +
                    ", the pads of the largest geometry (255 x 255 x 255)");
    }
    return static_cast<int>(v);
  }

  double Real(size_t col, bool require_finite) const {
    const std::string_view f = fields_[col];
    double v = 0;
    auto [p, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
    if (f.empty() || ec != std::errc() || p != f.data() + f.size()) {
      Fail(col, "expected a number");
    }
    if (require_finite && !std::isfinite(v)) Fail(col, "must be finite");
    return v;
  }

  std::string_view Text(size_t col) const { return fields_[col]; }

  [[noreturn]] void FailRow(const std::string& reason) const {
    throw InputError::AtLine(path_, line_, reason);
  }

 private:
  const std::string& path_;
  long line_;
  const std::vector<std::string>& header_;
  const std::vector<std::string_view>& fields_;
};

EventFeatures ParseRow(const RowParser& p, size_t n_extra) {
  EventFeatures f;
  f.run = p.Integer<int64_t>(0, INT64_MIN);
  f.event = p.Integer<uint64_t>(1, 0);
  if (f.event > kMaxEventNumber) p.Fail(1, EventOutOfRange(f.event));
  f.particle = std::string(p.Text(2));
  f.energy_gev = p.Real(3, true);
  if (f.energy_gev < 0) p.Fail(3, "must be >= 0");
  f.nhit = p.Count(4);
  f.n1 = p.Count(5);
  f.n2 = p.Count(6);
  f.n3 = p.Count(7);
  f.nht = p.Count(8);
  f.nht1 = p.Count(9);
  f.nht2 = p.Count(10);
  f.nht3 = p.Count(11);
  f.ntracks = p.Count(12);
  const int64_t start = p.Integer<int64_t>(13, -1);
  if (start >= kMaxGeometryLayers) {
    p.Fail(13, "must be -1 or a layer below " + std::to_string(kMaxGeometryLayers));
  }
  f.shower_start = static_cast<int>(start);
  if (static_cast<int64_t>(f.n1) + f.n2 + f.n3 != f.nhit) {
    p.FailRow("inconsistent counts: n1+n2+n3 = " +
              std::to_string(static_cast<int64_t>(f.n1) + f.n2 + f.n3) + " but nhit = " +
              std::to_string(f.nhit));
  }
  if (static_cast<int64_t>(f.nht1) + f.nht2 + f.nht3 != f.nht) {
    p.FailRow("inconsistent counts: nht1+nht2+nht3 = " +
              std::to_string(static_cast<int64_t>(f.nht1) + f.nht2 + f.nht3) +
              " but nht = " + std::to_string(f.nht));
  }
  if (f.nht1 > f.n1 || f.nht2 > f.n2 || f.nht3 > f.n3) {
    p.FailRow("inconsistent counts: a track-hit count nht_t exceeds n_t");
  }
  if (f.ntracks > f.nhit) {  // every track holds hits of its own
    p.FailRow("inconsistent counts: ntracks = " + std::to_string(f.ntracks) +
              " exceeds nhit = " + std::to_string(f.nhit));
  }
  f.extra.resize(n_extra);
  for (size_t e = 0; e < n_extra; ++e) f.extra[e] = p.Real(14 + e, false);
  return f;
}

// Checks the header line; returns the column names.
std::vector<std::string> ParseHeader(const std::string& path, long line_no,
                                     std::string_view line) {
  std::vector<std::string_view> fields;
  SplitCsvFields(line, &fields);
  const auto& fixed = FeatureColumns();
  if (fields.size() < fixed.size()) {
    throw InputError::AtLine(path, line_no,
                             "header has " + std::to_string(fields.size()) +
                                 " columns, expected at least " +
                                 std::to_string(fixed.size()) + " starting 'run,event,...'");
  }
  std::vector<std::string> names;
  for (size_t c = 0; c < fields.size(); ++c) {
    const std::string name(fields[c]);
    if (c < fixed.size() && name != fixed[c]) {
      throw InputError::AtLine(path, line_no,
                               "header column " + std::to_string(c + 1) + " is '" + name +
                                   "', expected '" + fixed[c] + "'");
    }
    if (name.empty()) {
      throw InputError::AtLine(path, line_no,
                               "header column " + std::to_string(c + 1) + " is empty");
    }
    for (const auto& previous : names) {
      if (previous == name) {
        throw InputError::AtLine(path, line_no, "duplicate header column '" + name + "'");
      }
    }
    names.push_back(name);
  }
  return names;
}

}  // namespace

struct FeaturesWriter::Impl {
  AtomicFile file;
  std::vector<std::string> extra_columns;
  std::string buffer;
  bool rows_written = false;
  explicit Impl(const std::string& path) : file(path) {}
  void Flush() {
    file.Write(buffer);
    buffer.clear();
  }
  // The provenance and the header line, in the empty buffer.
  void Header() {
    std::string& b = buffer;
    b = ProvenanceCsvComment(ProcessProvenance());  // "# sdhcal_version=..." lines, or nothing
    const auto& fixed = FeatureColumns();
    for (size_t c = 0; c < fixed.size(); ++c) {
      if (c) b += ',';
      b += fixed[c];
    }
    for (const auto& name : extra_columns) {
      if (name.empty() || name.find_first_of(",\n\r") != std::string::npos) {
        throw std::invalid_argument("FeaturesWriter: bad extra column name '" + name + "'");
      }
      b += ',';
      b += name;
    }
    b += '\n';
  }
};

FeaturesWriter::FeaturesWriter(const std::string& path, std::vector<std::string> extra_columns)
    : impl_(std::make_unique<Impl>(path)) {
  impl_->extra_columns = std::move(extra_columns);
  impl_->Header();
}

void FeaturesWriter::SetExtraColumns(std::vector<std::string> extra_columns) {
  if (!impl_ || impl_->rows_written) {
    throw std::logic_error("FeaturesWriter::SetExtraColumns after a row or Close");
  }
  impl_->extra_columns = std::move(extra_columns);
  impl_->Header();
}

FeaturesWriter::~FeaturesWriter() = default;

void FeaturesWriter::Write(const EventFeatures& row) {
  if (!impl_) throw std::logic_error("FeaturesWriter::Write after Close");
  if (row.extra.size() != impl_->extra_columns.size()) {
    throw std::invalid_argument("FeaturesWriter: row has " + std::to_string(row.extra.size()) +
                                " extra values, header has " +
                                std::to_string(impl_->extra_columns.size()));
  }
  if (row.event > kMaxEventNumber) {  // its reader would refuse it
    throw std::invalid_argument("FeaturesWriter: " + EventOutOfRange(row.event));
  }
  if (row.particle.find_first_of(",\n\r") != std::string::npos) {
    throw std::invalid_argument("FeaturesWriter: particle name contains a separator");
  }
  impl_->rows_written = true;
  std::string& b = impl_->buffer;
  AppendInt(b, row.run);
  b += ',';
  AppendUint(b, row.event);
  b += ',';
  b += row.particle;
  b += ',';
  b += FormatDouble(row.energy_gev);
  for (int v : {row.nhit, row.n1, row.n2, row.n3, row.nht, row.nht1, row.nht2, row.nht3,
                row.ntracks, row.shower_start}) {
    b += ',';
    AppendInt(b, v);
  }
  for (double v : row.extra) {
    b += ',';
    b += FormatDouble(v);
  }
  b += '\n';
  if (b.size() >= kWriteChunkBytes) impl_->Flush();
}

void FeaturesWriter::Close() {
  if (!impl_) return;
  impl_->Flush();
  impl_->file.Commit();
  impl_.reset();
}

std::vector<std::string> ReadFeatures(const std::string& path,
                                      const std::function<void(const EventFeatures&)>& fn) {
  LineReader in(path, "features file");
  std::string_view line;
  std::vector<std::string> header;
  std::vector<std::string_view> fields;
  bool blank_seen = false;
  long blank_line = 0;
  while (in.Next(&line)) {
    const long line_no = in.line();
    if (line.empty()) {
      if (!blank_seen) blank_line = line_no;
      blank_seen = true;
      continue;
    }
    if (blank_seen) throw InputError::AtLine(path, blank_line, "empty line inside the table");
    if (header.empty()) {
      if (line[0] == '#') continue;  // leading "# key=value" metadata / comments
      header = ParseHeader(path, line_no, line);
      continue;
    }
    SplitCsvFields(line, &fields);
    if (fields.size() != header.size()) {
      throw InputError::AtLine(path, line_no,
                               "row has " + std::to_string(fields.size()) +
                                   " columns, header has " + std::to_string(header.size()));
    }
    RowParser parser(path, line_no, header, fields);
    fn(ParseRow(parser, header.size() - FeatureColumns().size()));
  }
  if (header.empty()) throw in.NoHeader("header line");
  return std::vector<std::string>(header.begin() + FeatureColumns().size(), header.end());
}

std::vector<EventFeatures> ReadAllFeatures(const std::vector<std::string>& paths) {
  std::vector<EventFeatures> rows;
  std::vector<std::string> first_extra;
  for (size_t f = 0; f < paths.size(); ++f) {
    auto extra = ReadFeatures(paths[f], [&](const EventFeatures& row) { rows.push_back(row); });
    if (f == 0) {
      first_extra = std::move(extra);
    } else if (extra != first_extra) {
      throw InputError(paths[f] + ": extra columns differ from those of " + paths[0]);
    }
  }
  return rows;
}

}  // namespace sdhcal
