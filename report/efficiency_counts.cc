#include "report/efficiency_counts.h"

#include <charconv>
#include <cmath>
#include <map>
#include <stdexcept>

#include "core/event.h"
#include "core/printable.h"
#include "core/provenance.h"
#include "io/atomic_file.h"
#include "io/csv_fields.h"
#include "io/csv_metadata.h"
#include "io/input_error.h"
#include "io/line_reader.h"
#include "io/provenance_csv.h"
#include "core/config_text.h"

namespace sdhcal {
namespace {

constexpr const char* kFormat = "sdhcal-effmap-counts";
// Version 2 (issue 34): every counted crossing in its ASIC's row, dead_crossings, tracks_found,
// vetoed_short and eff.min_tracks (version 1 counted only crossings 2 cm inside an ASIC).
constexpr const char* kVersion = "2";
constexpr const char* kColumns =
    "layer,asic,tracks,efficient,sum_mult,sum_mult2,dead,dead_crossings";
constexpr size_t kNumColumns = 8;

std::string Join(const std::vector<int>& v) {
  std::string s;
  for (size_t n = 0; n < v.size(); ++n) {
    if (n) s += ',';
    s += std::to_string(v[n]);
  }
  return s;
}

// The settings every part of a merge must share, as "key=value" lines, in a fixed order.
std::vector<std::pair<std::string, std::string>> Settings(const Geometry& g,
                                                          const EfficiencyConfig& c) {
  const auto d = [](double v) { return FormatDouble(v); };
  return {
      {"geometry.layers", std::to_string(g.n_layers)},
      {"geometry.layer_pitch_cm", d(g.layer_pitch_cm)},
      {"geometry.pads_x", std::to_string(g.n_pads_x)},
      {"geometry.pads_y", std::to_string(g.n_pads_y)},
      {"geometry.pad_pitch_cm", d(g.pad_pitch_cm)},
      {"geometry.asic_pads", std::to_string(g.asic_pads)},
      {"geometry.absorber_cm", d(g.absorber_cm)},
      {"geometry.lambda_i_cm", d(g.lambda_i_cm)},
      {"geometry.x0_cm", d(g.x0_cm)},
      {"geometry.thresholds_pc",
       d(g.thresholds_pc[0]) + "," + d(g.thresholds_pc[1]) + "," + d(g.thresholds_pc[2])},
      {"eff.search_radius_cm", d(c.search_radius_cm)},
      {"eff.edge_margin_cm", d(c.edge_margin_cm)},
      {"eff.busy_radius_cm", d(c.busy_radius_cm)},
      {"eff.busy_max_hits", std::to_string(c.busy_max_hits)},
      {"eff.min_layers_each_side", std::to_string(c.min_layers_each_side)},
      {"eff.min_tracks", std::to_string(c.min_tracks)},
      {"eff.dead_layers", Join(c.dead_layers)},
      {"eff.dead_asics", FormatDeadAsics(c.dead_asics)},
  };
}

std::string SettingsText(const EfficiencyMap& map) {
  std::string s;
  for (const auto& [k, v] : Settings(map.geometry(), map.config())) s += k + "=" + v + "\n";
  return s;
}

int64_t WholeNumber(double v, const std::string& path) {
  const auto n = static_cast<int64_t>(v);
  if (static_cast<double>(n) != v) throw OutputError(path + ": a count is not a whole number");
  return n;
}

void AppendRow(int k, int asic, const EfficiencyCell& c, bool dead, const std::string& path,
               std::string* out) {
  *out += std::to_string(k) + "," + std::to_string(asic) + "," + std::to_string(c.tracks) + "," +
          std::to_string(c.efficient) + "," + std::to_string(WholeNumber(c.sum_mult, path)) + "," +
          std::to_string(WholeNumber(c.sum_mult2, path)) + "," + (dead ? "1" : "0") + "," +
          std::to_string(c.dead_crossings) + "\n";
}

// Reads the "# key=value" header and the table of a counts file.
class CountsParser {
 public:
  explicit CountsParser(const std::string& path) : path_(path), in_(path, "effmap counts file") {}

  EfficiencyCounts Parse() {
    std::string_view line;
    bool header = false;
    while (in_.Next(&line)) {
      if (line.empty() || line[0] != '#') {
        header = true;
        break;
      }
      const size_t eq = line.find('=');
      if (line.size() < 3 || line[1] != ' ' || eq == std::string_view::npos) {
        Fail("expected '# key=value'");
      }
      const std::string key(line.substr(2, eq - 2));
      if (!meta_.emplace(key, std::string(line.substr(eq + 1))).second) {
        Fail("key '" + Printable(key) + "' appears twice");
      }
    }
    if (!header) throw in_.NoHeader("counts header");
    if (Get("format") != kFormat)
      Fail("not an effmap counts file (format is not " + std::string(kFormat) + ")");
    if (Get("version") != kVersion) Fail("unsupported version '" + Printable(Get("version")) + "'");
    if (line != kColumns) Fail("expected the header '" + std::string(kColumns) + "'");
    const Geometry geometry = ParseGeometry();
    EfficiencyCounts c{EfficiencyMap(geometry, ParseConfig(geometry)), {}};
    c.info.shard = ParseShard(Get("shard"));
    c.info.events = Int<uint64_t>("events");
    c.info.out_of_geometry_drop = Int<int>("out_of_geometry_drop") != 0;
    c.info.out_of_geometry_dropped = Int<uint64_t>("out_of_geometry_dropped");
    for (size_t n = 0; meta_.count("input." + std::to_string(n)); ++n) {
      c.info.inputs.push_back(Get("input." + std::to_string(n)));
    }
    c.info.provenance = ParseProvenanceLines();
    EfficiencyTotals totals;
    totals.tracks_found = Int<int64_t>("tracks_found");
    totals.tracks_used = Int<int64_t>("tracks_used");
    totals.vetoed_busy = Int<int64_t>("vetoed_busy");
    totals.vetoed_edge = Int<int64_t>("vetoed_edge");
    totals.vetoed_dead = Int<int64_t>("vetoed_dead");
    totals.vetoed_short = Int<int64_t>("vetoed_short");
    c.map.SetTotals(totals);
    const Geometry& g = c.map.geometry();
    std::vector<std::string_view> f;
    for (int k = 0; k < g.n_layers; ++k) {
      for (int a = -1; a < g.AsicsPerLayer(); ++a) {
        if (!in_.Next(&line))
          Fail("ends before the row of layer " + std::to_string(k) + ", asic " + std::to_string(a));
        SplitCsvFields(line, &f);
        if (f.size() != kNumColumns) {
          Fail("expected " + std::to_string(kNumColumns) + " fields, found " +
               std::to_string(f.size()));
        }
        if (Field<int>(f[0]) != k || Field<int>(f[1]) != a) {
          Fail("expected the row of layer " + std::to_string(k) + ", asic " + std::to_string(a));
        }
        EfficiencyCell cell;
        cell.tracks = Field<int64_t>(f[2]);
        cell.efficient = Field<int64_t>(f[3]);
        cell.sum_mult = static_cast<double>(Field<int64_t>(f[4]));
        cell.sum_mult2 = static_cast<double>(Field<int64_t>(f[5]));
        cell.dead_crossings = Field<int64_t>(f[7]);
        if (cell.tracks < 0 || cell.efficient < 0 || cell.efficient > cell.tracks ||
            cell.sum_mult < 0 || cell.sum_mult2 < 0 || cell.dead_crossings < 0) {
          Fail("counts must be >= 0 with efficient <= tracks");
        }
        c.map.SetCell(k, a, cell);
      }
    }
    if (in_.Next(&line)) Fail("rows after the last ASIC of the last layer");
    return c;
  }

 private:
  [[noreturn]] void Fail(const std::string& why) const {
    throw InputError::AtLine(path_, in_.line(), why);
  }
  const std::string& Get(const std::string& key) const {
    const auto it = meta_.find(key);
    if (it == meta_.end()) throw InputError(path_ + ": no '# " + key + "=' line");
    return it->second;
  }
  template <typename T>
  T Number(std::string_view text, const std::string& what) const {
    T v{};
    const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || ec != std::errc() || p != text.data() + text.size()) {
      throw InputError::AtLine(path_, in_.line(),
                               what + ": '" + Printable(text) + "' is not a number");
    }
    return v;
  }
  template <typename T>
  T Int(const std::string& key) const {
    return Number<T>(Get(key), "'" + key + "'");
  }
  template <typename T>
  T Field(std::string_view f) const {
    return Number<T>(f, "field");
  }
  double Real(const std::string& key) const { return Number<double>(Get(key), "'" + key + "'"); }

  Geometry ParseGeometry() const {
    Geometry g;
    g.n_layers = Int<int>("geometry.layers");
    g.layer_pitch_cm = Real("geometry.layer_pitch_cm");
    g.n_pads_x = Int<int>("geometry.pads_x");
    g.n_pads_y = Int<int>("geometry.pads_y");
    g.pad_pitch_cm = Real("geometry.pad_pitch_cm");
    g.asic_pads = Int<int>("geometry.asic_pads");
    g.absorber_cm = Real("geometry.absorber_cm");
    g.lambda_i_cm = Real("geometry.lambda_i_cm");
    g.x0_cm = Real("geometry.x0_cm");
    std::vector<std::string_view> t;
    const std::string& thresholds = Get("geometry.thresholds_pc");
    SplitCsvFields(thresholds, &t);
    if (t.size() != 3) throw InputError(path_ + ": 'geometry.thresholds_pc' needs 3 values");
    for (int n = 0; n < 3; ++n) g.thresholds_pc[n] = Number<double>(t[n], "threshold");
    try {
      g.Validate();
    } catch (const std::exception& e) {
      throw InputError(path_ + ": " + e.what());
    }
    return g;
  }
  EfficiencyConfig ParseConfig(const Geometry& geometry) const {
    EfficiencyConfig c;
    c.search_radius_cm = Real("eff.search_radius_cm");
    c.edge_margin_cm = Real("eff.edge_margin_cm");
    c.busy_radius_cm = Real("eff.busy_radius_cm");
    c.busy_max_hits = Int<int>("eff.busy_max_hits");
    c.min_layers_each_side = Int<int>("eff.min_layers_each_side");
    c.min_tracks = Int<int>("eff.min_tracks");
    std::vector<std::string_view> layers;
    const std::string& dead = Get("eff.dead_layers");
    if (!dead.empty()) {
      SplitCsvFields(dead, &layers);
      for (const auto l : layers) c.dead_layers.push_back(Number<int>(l, "dead layer"));
    }
    try {
      c.dead_asics = ParseDeadAsics(Get("eff.dead_asics"));
      c.Validate(geometry);
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      throw InputError(path_ + ": " + e.what());
    }
    return c;
  }

  // The sdhcal_* lines (core/provenance.h), %XX-escaped as in the hit CSV's metadata; none
  // in a file written before provenance was recorded, or by a library call.
  Provenance ParseProvenanceLines() const {
    const auto value = [&](const char* key) {
      const auto it = meta_.find(key);
      return it == meta_.end() ? std::string() : UnescapeMetadata(it->second);
    };
    if (!meta_.count("sdhcal_command")) return {};
    try {
      return ParseProvenance(value("sdhcal_version"), value("sdhcal_command"),
                             value("sdhcal_settings"));
    } catch (const std::exception& e) {
      throw InputError(path_ + ": " + e.what());
    }
  }

  std::string path_;
  LineReader in_;
  std::map<std::string, std::string> meta_;
};

}  // namespace

void WriteEfficiencyCounts(const EfficiencyMap& map, const EfficiencyRunInfo& info,
                           const std::string& path) {
  std::string out = std::string("# format=") + kFormat + "\n# version=" + kVersion +
                    "\n# shard=" + info.shard.ToString() +
                    "\n# events=" + std::to_string(info.events) +
                    "\n# out_of_geometry_drop=" + (info.out_of_geometry_drop ? "1" : "0") +
                    "\n# out_of_geometry_dropped=" + std::to_string(info.out_of_geometry_dropped) +
                    "\n# tracks_found=" + std::to_string(map.totals().tracks_found) +
                    "\n# tracks_used=" + std::to_string(map.tracks_used()) +
                    "\n# vetoed_busy=" + std::to_string(map.vetoed_busy()) +
                    "\n# vetoed_edge=" + std::to_string(map.vetoed_edge()) +
                    "\n# vetoed_dead=" + std::to_string(map.vetoed_dead()) +
                    "\n# vetoed_short=" + std::to_string(map.totals().vetoed_short) + "\n" +
                    ProvenanceCsvComment(info.provenance);
  for (size_t n = 0; n < info.inputs.size(); ++n) {
    if (Printable(info.inputs[n], info.inputs[n].size()) != info.inputs[n]) {
      throw OutputError(path + ": the input name '" + Printable(info.inputs[n]) +
                        "' holds a byte a counts line cannot carry");
    }
    out += "# input." + std::to_string(n) + "=" + info.inputs[n] + "\n";
  }
  for (const auto& [k, v] : Settings(map.geometry(), map.config())) {
    out += "# " + k + "=" + v + "\n";
  }
  out += std::string(kColumns) + "\n";
  const Geometry& g = map.geometry();
  for (int k = 0; k < g.n_layers; ++k) {
    AppendRow(k, -1, map.layer(k), map.IsDeadLayer(k), path, &out);
    for (int a = 0; a < g.AsicsPerLayer(); ++a) {
      AppendRow(k, a, map.asic(k, a), map.IsDeadLayer(k) || map.IsDeadAsic(k, a), path, &out);
    }
  }
  WriteFileAtomically(path, out);
}

EfficiencyCounts ReadEfficiencyCounts(const std::string& path) {
  return CountsParser(path).Parse();
}

EfficiencyCounts MergeEfficiencyCounts(const std::vector<EfficiencyCounts>& parts,
                                       const std::vector<std::string>& names) {
  if (parts.empty()) throw std::invalid_argument("nothing to merge");
  EfficiencyCounts out{EfficiencyMap(parts[0].map.geometry(), parts[0].map.config()), {}};
  out.info.out_of_geometry_drop = parts[0].info.out_of_geometry_drop;
  // The merged report is the parts' work, not the merge's: it carries their provenance.
  out.info.provenance = parts[0].info.provenance;
  const std::string settings = SettingsText(parts[0].map);
  const auto fail = [&](size_t p, const std::string& why) {
    throw InputError(names[p] + ": " + why);
  };
  // `group` > 0: the parts still to come of the run of shards that `parts[leader]` opened.
  uint64_t group = 0;
  size_t leader = 0;
  for (size_t p = 0; p < parts.size(); ++p) {
    const EfficiencyCounts& part = parts[p];
    if (SettingsText(part.map) != settings) {
      fail(p, "its geometry or efficiency settings differ from those of " + names[0]);
    }
    if (part.info.provenance != out.info.provenance) {
      fail(p, "made by another version, command or settings than " + names[0] + " (its '" +
                  part.info.provenance.version + "', 'sdhcal " + part.info.provenance.command +
                  "' against '" + out.info.provenance.version + "', 'sdhcal " +
                  out.info.provenance.command + "'; the sdhcal_* lines of counts.csv)");
    }
    if (part.info.out_of_geometry_drop != out.info.out_of_geometry_drop) {
      fail(p, "read with another --out_of_geometry than " + names[0]);
    }
    const Shard& s = part.info.shard;
    if (group > 0) {  // inside a run of shards: the next one, of the same inputs
      const Shard& first = parts[leader].info.shard;
      if (s.count != first.count || s.index != first.count - group ||
          part.info.inputs != parts[leader].info.inputs) {
        fail(leader, "shard " + std::to_string(first.count - group) + "/" +
                         std::to_string(first.count) +
                         " of the same inputs must follow it (list shards 0 … N-1 in order)");
      }
      --group;
    } else {
      if (s.index != 0) {
        fail(p, "is shard " + s.ToString() + ", but shard 0/" + std::to_string(s.count) +
                    " must come first");
      }
      // Inputs count once per run of shards and once per whole run.
      out.info.inputs.insert(out.info.inputs.end(), part.info.inputs.begin(),
                             part.info.inputs.end());
      group = s.count - 1;
      leader = p;
    }
    out.info.events += part.info.events;
    out.info.out_of_geometry_dropped += part.info.out_of_geometry_dropped;
    out.map.Merge(part.map);
  }
  if (group > 0) {
    const Shard& first = parts[leader].info.shard;
    fail(leader, "shard " + std::to_string(first.count - group) + "/" +
                     std::to_string(first.count) +
                     " of the same inputs must follow it (list shards 0 … N-1 in order)");
  }
  return out;
}

}  // namespace sdhcal
