// The --select_* flags: the event selection of a calibration (calib::EventSelection).
// `calibrate` fits with them and records the selection in the constants file; `energy`
// applies the recorded selection, and only the flags given explicitly replace recorded
// values. One definition serves both, so each flag has one meaning and one default.
#pragma once

#include <string>
#include <vector>

#include "calib/feature_table.h"
#include "calib/selection.h"

namespace sdhcal::tools {

/// Names of the --select_* flags, for Command::flags. Inline, so that it is initialised
/// before any command registers, whatever the link order.
inline const std::vector<std::string> kSelectionFlags = {
    "select_particle",        "select_min_tracks",         "select_shower_start",
    "select_max_shower_start", "select_max_track_fraction", "select_fiducial",
    "select_centre_columns",  "select_fiducial_cm"};

/// The selection from every --select_* flag, defaults included (what `calibrate` fits with).
/// Throws std::invalid_argument naming the flag for a bad value.
calib::EventSelection SelectionFromFlags();

/// `recorded` with the --select_* flags given explicitly (on the command line or in a
/// flagfile) applied on top; their names are appended to `*given` when it is not null.
calib::EventSelection OverrideSelectionFromFlags(calib::EventSelection recorded,
                                                 std::vector<std::string>* given = nullptr);

}  // namespace sdhcal::tools
