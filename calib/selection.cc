#include "calib/selection.h"

#include "core/config_check.h"
#include "core/event.h"

#include <stdexcept>
#include <string>
#include <type_traits>

namespace sdhcal::calib {

std::string SplitName(TrainingSplit split) {
  switch (split) {
    case TrainingSplit::kAll: return "all";
    case TrainingSplit::kEven: return "even";
    case TrainingSplit::kOdd: return "odd";
  }
  return "?";
}

TrainingSplit ParseSplit(const std::string& name) {
  if (name == "all") return TrainingSplit::kAll;
  if (name == "even") return TrainingSplit::kEven;
  if (name == "odd") return TrainingSplit::kOdd;
  throw std::invalid_argument("unknown training split '" + name + "' (expected all, even or odd)");
}

bool InTraining(TrainingSplit split, uint64_t event) {
  switch (split) {
    case TrainingSplit::kAll: return true;
    case TrainingSplit::kEven: return event % 2 == 0;
    case TrainingSplit::kOdd: return event % 2 == 1;
  }
  return false;
}

bool InEvaluation(TrainingSplit split, uint64_t event) {
  return split == TrainingSplit::kAll || !InTraining(split, event);
}

std::string FiducialModeName(FiducialMode mode) {
  switch (mode) {
    case FiducialMode::kOff: return "off";
    case FiducialMode::kAuto: return "auto";
    case FiducialMode::kOn: return "on";
  }
  return "?";
}

FiducialMode ParseFiducialMode(const std::string& name) {
  if (name == "off") return FiducialMode::kOff;
  if (name == "auto") return FiducialMode::kAuto;
  if (name == "on") return FiducialMode::kOn;
  throw std::invalid_argument("unknown fiducial mode '" + name + "' (expected off, auto or on)");
}

SelectionFilter::SelectionFilter(const EventSelection& selection,
                                 const std::vector<std::string>& extra_columns)
    : selection_(selection) {
  if (selection.fiducial == FiducialMode::kOff) return;
  int xi = -1, yi = -1;
  for (size_t c = 0; c < extra_columns.size(); ++c) {
    if (extra_columns[c] == selection.centre_x_column) xi = static_cast<int>(c);
    if (extra_columns[c] == selection.centre_y_column) yi = static_cast<int>(c);
  }
  if (xi < 0 || yi < 0) {
    if (selection.fiducial == FiducialMode::kOn) {
      throw std::invalid_argument("the fiducial cut needs feature columns '" +
                                  selection.centre_x_column + "' and '" +
                                  selection.centre_y_column +
                                  "' (absent; use fiducial off or auto)");
    }
    return;
  }
  x_index_ = xi;
  y_index_ = yi;
}

bool SelectionFilter::Pass(const EventFeatures& f) const {
  const EventSelection& s = selection_;
  if (!(f.energy_gev > s.min_energy_gev)) return false;
  if (!s.particle.empty() && f.particle != s.particle) return false;
  if (f.ntracks < s.min_tracks) return false;
  if (s.require_shower_start && f.shower_start < 0) return false;
  if (f.nhit == 0) return false;
  if (s.max_shower_start >= 0 && f.shower_start > s.max_shower_start) return false;
  if (static_cast<double>(f.nht) / f.nhit > s.max_track_hit_fraction) return false;
  if (x_index_ >= 0) {
    const double x = f.extra[x_index_], y = f.extra[y_index_];
    if (!(x >= s.fiducial_min_cm && x <= s.fiducial_max_cm && y >= s.fiducial_min_cm &&
          y <= s.fiducial_max_cm)) {
      return false;
    }
  }
  return true;
}

nlohmann::ordered_json SelectionToJson(const EventSelection& s, bool fiducial_applied) {
  nlohmann::ordered_json j;
  j["particle"] = s.particle;
  j["min_tracks"] = s.min_tracks;
  j["require_shower_start"] = s.require_shower_start;
  j["max_track_hit_fraction"] = s.max_track_hit_fraction;
  j["max_shower_start"] = s.max_shower_start;
  j["fiducial"] = FiducialModeName(s.fiducial);
  j["fiducial_applied"] = fiducial_applied;
  j["centre_x_column"] = s.centre_x_column;
  j["centre_y_column"] = s.centre_y_column;
  j["fiducial_min_cm"] = s.fiducial_min_cm;
  j["fiducial_max_cm"] = s.fiducial_max_cm;
  j["min_energy_gev"] = s.min_energy_gev;
  return j;
}

namespace {
template <typename T>
T Get(const nlohmann::ordered_json& j, const char* key) {
  if (!j.contains(key)) throw std::runtime_error(std::string("missing key '") + key + "'");
  const auto& v = j.at(key);
  bool ok = false;
  if constexpr (std::is_same_v<T, bool>) {
    ok = v.is_boolean();
  } else if constexpr (std::is_same_v<T, std::string>) {
    ok = v.is_string();
  } else if constexpr (std::is_integral_v<T>) {
    ok = v.is_number_integer();
  } else {
    ok = v.is_number();
  }
  if (!ok) throw std::runtime_error(std::string("key '") + key + "' has the wrong type");
  return v.get<T>();
}
}  // namespace

void ValidateSelection(const EventSelection& s) {
  const RangeCheck check("event selection");
  check.Int(s.min_tracks, 0, 16581375, "min_tracks (--select_min_tracks)");
  check.Int(s.max_shower_start, -1, 254, "max_shower_start (--select_max_shower_start)");
  check.Closed(s.max_track_hit_fraction, 0, 1,
               "max_track_hit_fraction (--select_max_track_fraction)");
  check.Closed(s.fiducial_min_cm, -1000, 1000, "fiducial_min_cm (--select_fiducial_cm=min,max)");
  check.Closed(s.fiducial_max_cm, -1000, 1000, "fiducial_max_cm (--select_fiducial_cm=min,max)");
  if (!(s.fiducial_max_cm > s.fiducial_min_cm)) {
    check.Fail("fiducial_max_cm must exceed fiducial_min_cm (--select_fiducial_cm=min,max), got " +
               FormatDouble(s.fiducial_min_cm) + "," + FormatDouble(s.fiducial_max_cm));
  }
  check.Closed(s.min_energy_gev, 0, 1e4, "min_energy_gev");
}

EventSelection SelectionFromJson(const nlohmann::ordered_json& j) {
  if (!j.is_object()) throw std::runtime_error("expected an object");
  EventSelection s;
  s.particle = Get<std::string>(j, "particle");
  s.min_tracks = Get<int>(j, "min_tracks");
  s.require_shower_start = Get<bool>(j, "require_shower_start");
  s.max_track_hit_fraction = Get<double>(j, "max_track_hit_fraction");
  s.max_shower_start = Get<int>(j, "max_shower_start");
  try {
    s.fiducial = ParseFiducialMode(Get<std::string>(j, "fiducial"));
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("key 'fiducial': ") + e.what());
  }
  s.centre_x_column = Get<std::string>(j, "centre_x_column");
  s.centre_y_column = Get<std::string>(j, "centre_y_column");
  s.fiducial_min_cm = Get<double>(j, "fiducial_min_cm");
  s.fiducial_max_cm = Get<double>(j, "fiducial_max_cm");
  s.min_energy_gev = Get<double>(j, "min_energy_gev");
  try {
    ValidateSelection(s);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(e.what());
  }
  return s;
}

}  // namespace sdhcal::calib
