// SDHCAL 2012 prototype geometry and readout (SPEC §2). Units: cm.
#pragma once

#include <array>
#include <string>

namespace sdhcal {

/// Detector geometry. Defaults are the SDHCAL 2012 prototype; configs/sdhcal2012.flags
/// holds the same values. Pad and layer indices are 0-based.
struct Geometry {
  int n_layers = 48;               ///< active layers along z
  double layer_pitch_cm = 2.6131;  ///< distance between consecutive active layers
  int n_pads_x = 96;               ///< pads per layer along x (index i)
  int n_pads_y = 96;               ///< pads per layer along y (index j)
  double pad_pitch_cm = 1.0408;    ///< pad pitch in x and y
  int asic_pads = 8;               ///< an ASIC reads asic_pads × asic_pads pads
  double absorber_cm = 2.0;        ///< steel per layer
  double lambda_i_cm = 16.77;      ///< nuclear interaction length of iron
  double x0_cm = 1.757;            ///< radiation length of iron
  std::array<double, 3> thresholds_pc{0.114, 5.0, 15.0};  ///< the three GRPC thresholds

  /// Pad centre x in cm: (i + 0.5) · pitch.
  double X(double i) const { return (i + 0.5) * pad_pitch_cm; }
  /// Pad centre y in cm: (j + 0.5) · pitch.
  double Y(double j) const { return (j + 0.5) * pad_pitch_cm; }
  /// Layer position z in cm: k · layer pitch.
  double Z(double k) const { return k * layer_pitch_cm; }
  /// Active width along x and y in cm.
  double WidthX() const { return n_pads_x * pad_pitch_cm; }
  double WidthY() const { return n_pads_y * pad_pitch_cm; }

  /// ASIC columns and rows per layer (12 × 12 by default).
  int AsicsX() const { return (n_pads_x + asic_pads - 1) / asic_pads; }
  int AsicsY() const { return (n_pads_y + asic_pads - 1) / asic_pads; }
  int AsicsPerLayer() const { return AsicsX() * AsicsY(); }
  /// ASIC index within a layer, 0-based: row · AsicsX() + column, column = i / 8, row = j / 8.
  int Asic(int i, int j) const { return (j / asic_pads) * AsicsX() + i / asic_pads; }

  /// True when (i, j, k) is a pad of the detector.
  bool Contains(long i, long j, long k) const {
    return i >= 0 && i < n_pads_x && j >= 0 && j < n_pads_y && k >= 0 && k < n_layers;
  }
  /// Flat pad index k·nx·ny + j·nx + i, for per-pad scratch tables.
  int PadIndex(int i, int j, int k) const { return (k * n_pads_y + j) * n_pads_x + i; }
  int NumPads() const { return n_layers * n_pads_x * n_pads_y; }

  /// Absorber thickness per layer in interaction and radiation lengths (0.119 λ_I, 1.14 X0).
  double LayerLambda() const { return absorber_cm / lambda_i_cm; }
  double LayerX0() const { return absorber_cm / x0_cm; }

  /// Throws std::invalid_argument naming the field, its flag and the valid range: counts in
  /// 1 … 255, lengths finite and > 0, three increasing thresholds > 0.
  void Validate() const;
};

/// The largest geometry Validate accepts: 255 pads along x and y, 255 layers. No event of
/// any geometry has more hits than kMaxGeometryPads (no reader accepts a pad twice), which
/// bounds the counts of files that do not say which geometry made them (features, tracks).
inline constexpr int kMaxGeometryLayers = 255;
inline constexpr int kMaxGeometryPads = 255 * 255 * 255;

/// "0.114,5,15": the thresholds as the --thresholds_pc flag and the run metadata write them.
std::string FormatThresholds(const Geometry& geometry);

}  // namespace sdhcal
