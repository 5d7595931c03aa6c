// GRPC digitisation (SPEC §6): per-layer efficiency and dead ASICs, a Polya (gamma)
// avalanche charge, induction of the charge on the pads, charge summed per pad, the three
// thresholds, and random noise hits. Charges in pC, lengths in cm.
#pragma once

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "core/event.h"
#include "core/geometry.h"
#include "sim/crossing.h"
#include "core/random.h"

namespace sdhcal::sim {

struct DigitizerConfig {
  /// Detection efficiency of a MIP crossing, all layers (SPEC §6: 0.96; paper §3.1 fig. 4).
  double efficiency = 0.96;
  /// Per-layer overrides (layer k 0-based, efficiency in [0, 1]).
  std::vector<std::pair<int, double>> layer_efficiency;
  /// Dead ASICs as (layer, ASIC index within the layer, Geometry::Asic): they fire nothing.
  std::vector<std::pair<int, int>> dead_asics;
  /// Mean avalanche charge of one MIP, pC, and the Polya (gamma) shape of its distribution
  /// (1 = exponential). 5.2 pC and shape 1 give the threshold fractions 0.82 / 0.16 / 0.019 of
  /// the muons of run 715480 far from the beam (docs/SIMULATION.md, "Two models"). The
  /// "simdigital" model keeps SimDigital's shape 2.3 with 5.3 pC, which gives the Geant4 +
  /// SimDigital reference's fractions with our nominal 0.114 / 5 / 15 pC thresholds
  /// (SimDigital: ≈ 5.56 pC with effective thresholds 0.114 / 6.1 / 16.8 pC).
  double charge_mean_pc = 5.2;
  double polya_shape = 1.0;
  /// Mean number of pads fired by one perpendicular MIP: 1.78, measured by `effmap` on the
  /// muons of run 715480 (SPEC §6 and paper §3.1: about 1.7, which "simdigital" keeps). The
  /// induction width is solved for at construction to reproduce it.
  double mip_multiplicity = 1.78;
  /// The mean charge grows as (relative ionisation)^exponent: stopping particles give
  /// higher-threshold hits (paper §3.2 footnote).
  double ionisation_exponent = 0.7;
  /// Cap on the charge factor from ionisation.
  double max_charge_factor = 15.0;
  /// Gain loss under the beam (the GRPCs' rate effect: the resistive plates' current under the
  /// beam's particle flux lowers the field in the gas where the beam and its showers cross).
  /// The mean avalanche charge is multiplied by 1 − loss · exp(−r / radius), r the distance
  /// of the pad centre from the beam axis. Measured on the muons of run 715480 by their
  /// distance from the run's showers (docs/SIMULATION.md); 0 switches it off.
  double beam_gain_loss = 0.4;
  double beam_gain_radius_cm = 10.0;
  /// Where the beam axis crosses the gaps, cm (the Simulator sets the beam spot's centre);
  /// unset = the detector centre. The efficiency, averaged over a pad, stays `efficiency`
  /// everywhere: the avalanche probability makes up for the lower detection probability of a
  /// smaller charge (as it does at the nominal gain, where a pad's corner is below the average
  /// and its centre above; at a corner under the beam the smaller charge widens that dip: a
  /// point beam on the central corner measures 0.903 instead of 0.926).
  std::optional<double> beam_axis_x_cm, beam_axis_y_cm;
  /// Mean number of noise hits per event at random pads (paper §4: about one).
  double noise_hits_per_event = 1.0;
  /// Insulating gap between neighbouring pads, cm (paper §2.2: 0.406 mm); charge induced
  /// there is lost.
  double pad_gap_cm = 0.0406;
  /// Induced fractions below this are dropped (they cannot reach the first threshold unless
  /// hundreds of them add up).
  double min_fraction = 2e-3;
  /// Avalanche positions are quantised to table_cells × table_cells cells per pad.
  int table_cells = 32;
};

/// Per-thread scratch: one accumulator per pad, reset after each event (O(touched pads)).
class DigitizerScratch {
 public:
  struct Pad {
    float charge = 0;          // summed charge, pC
    float current_q = 0;       // charge of the segment being accumulated
    float best_q = 0;          // largest charge of a single segment so far
    int32_t current_seg = -2;  // -2 = untouched
    int32_t best_seg = -1;
    bool noise = false;
  };
  std::vector<Pad> pads;
  std::vector<uint64_t> touched_bits;  // one bit per pad, in PadIndex order
  std::vector<int32_t> order;          // crossings stably sorted by layer
  std::vector<int32_t> layer_start;
  int32_t lo_word = 0, hi_word = -1;   // range of touched bitmap words

  /// Marks pad `index` as touched.
  void Touch(int32_t index);
};

class Digitizer {
 public:
  /// Builds the induction table and solves its width for config.mip_multiplicity.
  /// Throws std::invalid_argument for inconsistent settings (bad layer or ASIC index,
  /// efficiency outside [0, 1], unreachable multiplicity).
  Digitizer(const DigitizerConfig& config, const Geometry& geometry);

  /// Turns the crossings of one event into hits sorted by (k, j, i), unique per pad.
  /// Crossings must be grouped by segment (all of one segment's crossings contiguous) for
  /// the per-pad "segment with most charge" to be exact. Appends nothing for dead ASICs.
  /// `efficiency_factor` (0 … 1) multiplies every avalanche's probability: the loss during a
  /// spill (sim/spill.h); 1 leaves the events bit for bit as without it.
  void Digitize(const std::vector<GapCrossing>& crossings, Rng& rng, DigitizerScratch* scratch,
                std::vector<Hit>* hits, double efficiency_factor = 1.0) const;

  /// Induction profile parameter d (cm): the fraction of charge on a pad is the integral of
  /// d / (2π (r² + d²)^{3/2}) over its area.
  double induction_width_cm() const { return width_cm_; }
  /// Probability that an efficient avalanche crosses the first threshold on some pad.
  double detection_probability() const { return p_detect_; }
  /// Mean pads fired per detected perpendicular MIP, as calibrated.
  double calibrated_multiplicity() const { return calibrated_multiplicity_; }
  /// Efficiency in effect for layer k.
  double layer_efficiency(int k) const { return layer_eff_[k]; }
  bool IsDead(int i, int j, int k) const {
    return dead_[k * asics_per_layer_ + geometry_.Asic(i, j)] != 0;
  }
  const DigitizerConfig& config() const { return config_; }

 private:
  void BuildTable(double width_cm, std::vector<float>* table) const;
  // Mean multiplicity and detection probability for induction width d (exact in the charge),
  // for a mean charge of gain × charge_mean_pc.
  void MipResponse(double width_cm, double gain, double* multiplicity, double* p_detect) const;
  // Per pad of a layer: the gain under the beam and the detection probability at that gain.
  void BuildGainMap();
  // The steps of Digitize: crossings in layer order, one avalanche induced on the pads,
  // random noise pads, then the touched pads turned into hits (and reset).
  void OrderByLayer(const std::vector<GapCrossing>& crossings, DigitizerScratch* scratch) const;
  void Avalanche(const GapCrossing& crossing, double efficiency_factor, Rng& rng,
                 DigitizerScratch* scratch) const;
  void AddNoise(Rng& rng, DigitizerScratch* scratch) const;
  void CollectHits(DigitizerScratch* scratch, std::vector<Hit>* hits) const;

  DigitizerConfig config_;
  Geometry geometry_;
  int asics_per_layer_ = 0;
  double width_cm_ = 0, p_detect_ = 1, calibrated_multiplicity_ = 0;
  double inv_pitch_ = 1, gamma_scale_ = 1;  // per-avalanche constants, set once
  std::vector<double> layer_eff_;
  std::vector<double> avalanche_prob_;  // per layer: efficiency / p_detect, capped at 1
  std::vector<uint8_t> dead_;           // per (layer, ASIC)
  std::vector<float> pad_gain_;         // per pad (j, i) of a layer; empty = no gain loss
  std::vector<float> pad_detect_;       // detection probability at that pad's gain
  std::vector<float> table_;            // [cell_y][cell_x][3 × 3] charge fractions
  // Per cell, the neighbours above min_fraction: offsets (di, dj) and fractions.
  struct Share {
    int8_t di, dj;
    float fraction;
  };
  std::vector<Share> shares_;
  std::vector<uint32_t> share_begin_;  // cells + 1 offsets into shares_
};

}  // namespace sdhcal::sim
