// Which events a calibration uses: the training half (by event number) and the SDHCAL-style
// event selection (at least one track, not muon-like, shower centre in the fiducial region).
// Both are recorded in the constants JSON so that the report applies the same cuts.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/features.h"

namespace sdhcal::calib {

/// Training half: even or odd event numbers, or all events (SPEC §5: even by default).
enum class TrainingSplit { kAll, kEven, kOdd };

std::string SplitName(TrainingSplit split);
/// Parses "all" / "even" / "odd"; throws std::invalid_argument otherwise.
TrainingSplit ParseSplit(const std::string& name);
/// True if `event` is in the training half.
bool InTraining(TrainingSplit split, uint64_t event);
/// True if `event` is in the evaluation half: the complement of the training half, or every
/// event for kAll.
bool InEvaluation(TrainingSplit split, uint64_t event);

/// Fiducial-cut policy: the cut needs the shower-centre columns among the features' extra
/// columns. kAuto applies it when they are present and records whether it did.
enum class FiducialMode { kOff, kAuto, kOn };
std::string FiducialModeName(FiducialMode mode);
FiducialMode ParseFiducialMode(const std::string& name);

/// Event selection before calibration, after the SDHCAL 2012 analysis' topological cuts
/// (the Hough paper §3.2 refers to them; the numbers here are this toolkit's defaults).
struct EventSelection {
  std::string particle;  ///< keep only this "particle" column value; "" keeps all
  /// At least this many HT tracks: "requiring at least one track segment rejects 99 % (97 %)
  /// of electromagnetic showers" at 10 (50) GeV (paper §3.3).
  int min_tracks = 1;
  /// Muon-like #1: no shower start was found (shower_start = −1): a muon or a pion that
  /// crossed without interacting.
  bool require_shower_start = true;
  /// Containment: reject showers starting after this layer (0-based); −1 disables. Late
  /// showers leak out of the back (48 layers ≈ 5.7 λ_I) and widen the E_reco tails.
  int max_shower_start = -1;
  /// Muon-like #2: the fraction N_HT / Nhit of hits on tracks is above this (a through-going
  /// track with little shower). 1 disables.
  double max_track_hit_fraction = 0.6;
  /// Fiducial cut on the shower centre (cm): centre_x, centre_y within [min, max].
  FiducialMode fiducial = FiducialMode::kAuto;
  std::string centre_x_column = "cog_x_cm";  ///< extra column with the shower centre x, cm
  std::string centre_y_column = "cog_y_cm";  ///< extra column with the shower centre y, cm
  double fiducial_min_cm = 10.0;  ///< lower edge of the fiducial square (layer is 99.9 cm)
  double fiducial_max_cm = 90.0;  ///< upper edge
  double min_energy_gev = 0.0;    ///< rows with energy_gev <= this are dropped (no beam energy)
};

/// Every setting of `s` in its range, named with its flag (core/config_check.h), the one
/// check that `calibrate`, `energy` and `report` make (issue 35): min_tracks 0 … 16581375,
/// max_shower_start −1 … 254, max_track_hit_fraction in [0, 1], the fiducial edges finite in
/// [−1000, 1000] cm with min < max, min_energy_gev in [0, 10^4]. NaN and ±inf fail every check.
/// Throws std::invalid_argument "event selection: ...".
void ValidateSelection(const EventSelection& s);

/// A selection bound to a features table: resolves the fiducial columns once.
class SelectionFilter {
 public:
  /// Throws std::invalid_argument when fiducial = kOn and a centre column is missing.
  SelectionFilter(const EventSelection& selection, const std::vector<std::string>& extra_columns);
  /// True if the event passes every cut.
  bool Pass(const EventFeatures& f) const;
  /// Whether the fiducial cut is applied.
  bool fiducial_applied() const { return x_index_ >= 0; }
  const EventSelection& selection() const { return selection_; }

 private:
  EventSelection selection_;
  int x_index_ = -1, y_index_ = -1;
};

/// JSON record of a selection (every field), plus whether the fiducial cut was applied.
nlohmann::ordered_json SelectionToJson(const EventSelection& s, bool fiducial_applied);
/// Inverse of SelectionToJson; throws std::runtime_error naming the bad key.
EventSelection SelectionFromJson(const nlohmann::ordered_json& j);

}  // namespace sdhcal::calib
