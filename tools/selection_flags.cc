#include "tools/selection_flags.h"

#include <gflags/gflags.h>
#include <glog/logging.h>

#include <stdexcept>

#include "core/event.h"
#include "tools/common_flags.h"

namespace {
const sdhcal::calib::EventSelection kSelection;  // the defaults of the flags below
const std::string kFiducial = sdhcal::calib::FiducialModeName(kSelection.fiducial);
const std::string kCentreColumns = kSelection.centre_x_column + "," + kSelection.centre_y_column;
const std::string kFiducialCm = sdhcal::FormatDouble(kSelection.fiducial_min_cm) + "," +
                                sdhcal::FormatDouble(kSelection.fiducial_max_cm);
}  // namespace

DEFINE_string(select_particle, kSelection.particle.c_str(),
              "Keep only this particle column value (empty: any)");
DEFINE_int32(select_min_tracks, kSelection.min_tracks,
             "Minimum number of HT tracks (>= 1 rejects 99% of EM showers, paper §3.3)");
DEFINE_bool(select_shower_start, kSelection.require_shower_start,
            "Require a shower start (events without one are muon-like)");
DEFINE_int32(select_max_shower_start, kSelection.max_shower_start,
             "Reject showers starting after this layer (0-based; -1 = off): containment");
DEFINE_double(select_max_track_fraction, kSelection.max_track_hit_fraction,
              "Reject muon-like events with N_HT/Nhit above this (1 = off)");
DEFINE_string(select_fiducial, kFiducial.c_str(),
              "Fiducial cut on the shower centre: off, auto (if the centre columns exist) or on");
DEFINE_string(select_centre_columns, kCentreColumns.c_str(),
              "Extra feature columns holding the shower centre x,y in cm");
DEFINE_string(select_fiducial_cm, kFiducialCm.c_str(),
              "Fiducial square: min,max in cm for x and y");

namespace sdhcal::tools {
namespace {

// Sets the field(s) of `s` that the flag `name` (one of kSelectionFlags) holds.
void ApplyFlag(const std::string& name, calib::EventSelection* s) {
  if (name == "select_particle") {
    s->particle = FLAGS_select_particle;
  } else if (name == "select_min_tracks") {
    s->min_tracks = FLAGS_select_min_tracks;
  } else if (name == "select_shower_start") {
    s->require_shower_start = FLAGS_select_shower_start;
  } else if (name == "select_max_shower_start") {
    s->max_shower_start = FLAGS_select_max_shower_start;
  } else if (name == "select_max_track_fraction") {
    s->max_track_hit_fraction = FLAGS_select_max_track_fraction;
  } else if (name == "select_fiducial") {
    try {
      s->fiducial = calib::ParseFiducialMode(FLAGS_select_fiducial);
    } catch (const std::invalid_argument& e) {  // the library's message names no flag
      throw std::invalid_argument(std::string("--select_fiducial: ") + e.what());
    }
  } else if (name == "select_centre_columns") {
    const auto cols = SplitList(FLAGS_select_centre_columns);
    if (cols.size() != 2) throw std::invalid_argument("--select_centre_columns needs two names");
    s->centre_x_column = cols[0];
    s->centre_y_column = cols[1];
  } else if (name == "select_fiducial_cm") {
    const auto box = SplitList(FLAGS_select_fiducial_cm);
    if (box.size() != 2) throw std::invalid_argument("--select_fiducial_cm needs min,max");
    s->fiducial_min_cm = ParseNumber(box[0], "--select_fiducial_cm");
    s->fiducial_max_cm = ParseNumber(box[1], "--select_fiducial_cm");
  } else {
    throw std::logic_error("no selection flag --" + name);
  }
}

}  // namespace

calib::EventSelection SelectionFromFlags() {
  calib::EventSelection s;
  for (const std::string& name : kSelectionFlags) ApplyFlag(name, &s);
  calib::ValidateSelection(s);
  return s;
}

calib::EventSelection OverrideSelectionFromFlags(calib::EventSelection recorded,
                                                 std::vector<std::string>* given) {
  for (const std::string& name : kSelectionFlags) {
    if (gflags::GetCommandLineFlagInfoOrDie(name.c_str()).is_default) continue;
    ApplyFlag(name, &recorded);
    if (given) given->push_back(name);
  }
  calib::ValidateSelection(recorded);  // the one check of calibrate, energy and report
  return recorded;
}

}  // namespace sdhcal::tools
