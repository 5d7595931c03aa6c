// The tables that place raw DAQ channels on pads (docs/FORMAT.md, "Raw DAQ readouts"): the
// HARDROC2 channel map, the ASIC shifts on a DIF, and the DIF geometry of a run period. CSV
// files as in ../shared/data/raw-daq/.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace sdhcal::raw {

/// Where one DIF sits: `plate` is the 1-based plate (layer) number of the table; dif_x and
/// dif_y are pad offsets added to I and J.
struct DifPlacement {
  bool present = false;  ///< the DIF is in the table
  bool pad = false;      ///< its type is "pad" (others: Cherenkov, scintillator, …)
  bool scintillator = false;  ///< its type is "scintillator" (Trivent ignores only these)
  int plate = 0;
  int dif_x = 0, dif_y = 0;
};

/// A pad in the tables' 1-based convention: I = 1 + map_i + shift_i + dif_x,
/// J = 32 − (map_j + shift_j) + dif_y, K = plate.
struct RawPad {
  int i = 0, j = 0, plate = 0;
};

class RawGeometry {
 public:
  /// Reads the three tables. `geometry` is a dif_geometry CSV whose first line is
  /// "# runs=FIRST-LAST…", then '#' comments, the header dif,k,dif_x,dif_y,type and one row
  /// per DIF (0 … 255, each once). `pad_map` has channel,map_i,map_j (64 rows, 0 … 63);
  /// `asic_shift` has asic,shift_i,shift_j (rows 1 … 48 needed, row 0 allowed). Throws
  /// InputError "FILE:LINE: reason".
  static RawGeometry Load(const std::string& geometry, const std::string& pad_map,
                          const std::string& asic_shift);

  /// The placement of DIF `dif` (present = false when absent from the table).
  const DifPlacement& Dif(int dif) const { return difs_[static_cast<uint8_t>(dif)]; }
  /// The pad of (DIF, ASIC 1 … 48, channel 0 … 63); the DIF must be a pad DIF.
  RawPad Pad(int dif, int asic, int channel) const {
    const DifPlacement& d = Dif(dif);
    const auto& [mi, mj] = channels_[channel];
    const auto& [si, sj] = asics_[asic];
    return RawPad{1 + mi + si + d.dif_x, 32 - (mj + sj) + d.dif_y, d.plate};
  }
  /// The highest plate of a pad DIF (1-based; 0 when the table has no pad DIF): the layers
  /// a run of this table needs (issue 33: run 726353's table has 55).
  int last_pad_plate() const {
    int last = 0;
    for (const DifPlacement& d : difs_) {
      if (d.pad && d.plate > last) last = d.plate;
    }
    return last;
  }
  /// The run range of the geometry table (its first line).
  int64_t first_run() const { return first_run_; }
  int64_t last_run() const { return last_run_; }

 private:
  std::array<DifPlacement, 256> difs_{};
  std::array<std::array<int, 2>, 64> channels_{};
  std::array<std::array<int, 2>, 49> asics_{};
  int64_t first_run_ = 0, last_run_ = 0;
};

}  // namespace sdhcal::raw
