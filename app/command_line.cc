#include "app/command_line.h"

#include <cstdint>
#include <numbers>
#include <stdexcept>

#include "core/event.h"
#include "core/printable.h"
#include "core/config_text.h"

namespace sdhcal::app {
namespace {

std::string Text(const std::string& v) { return v; }
std::string Text(bool v) { return v ? "true" : "false"; }
std::string Text(int v) { return std::to_string(v); }
std::string Text(int64_t v) { return std::to_string(v); }
std::string Text(uint64_t v) { return std::to_string(v); }
std::string Text(double v) { return FormatDouble(v); }

std::string Join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ",") + s;
  return out;
}

// Collects the flags of one command line.
class Flags {
 public:
  template <class T>
  Flags& Always(const char* name, const T& value) {
    list_.emplace_back(name, Text(value));
    return *this;
  }
  template <class T>
  Flags& IfChanged(const char* name, const T& value, const T& default_value) {
    if (!(value == default_value)) Always(name, value);
    return *this;
  }
  // A setting without a flag here must keep its default (see the header).
  template <class T>
  Flags& Unrendered(const char* what, const T& value, const T& default_value) {
    if (!(value == default_value)) {
      throw std::logic_error(std::string("command line: ") + what +
                             " differs from its default and has no flag here");
    }
    return *this;
  }
  FlagList list() && { return std::move(list_); }

 private:
  FlagList list_;
};

void GeometryFlags(const Geometry& g, Flags& f) {
  const Geometry d;
  f.IfChanged("layers", g.n_layers, d.n_layers)
      .IfChanged("layer_pitch_cm", g.layer_pitch_cm, d.layer_pitch_cm)
      .IfChanged("pads_x", g.n_pads_x, d.n_pads_x)
      .IfChanged("pads_y", g.n_pads_y, d.n_pads_y)
      .IfChanged("pad_pitch_cm", g.pad_pitch_cm, d.pad_pitch_cm)
      .IfChanged("asic_pads", g.asic_pads, d.asic_pads)
      .IfChanged("absorber_cm", g.absorber_cm, d.absorber_cm)
      .IfChanged("lambda_i_cm", g.lambda_i_cm, d.lambda_i_cm)
      .IfChanged("x0_cm", g.x0_cm, d.x0_cm)
      .IfChanged("thresholds_pc", FormatThresholds(g), FormatThresholds(d));
}

void ReaderFlags(const HitReaderOptions& r, Flags& f) {
  const HitReaderOptions d;
  f.IfChanged("lcio_collection", r.lcio_collection, d.lcio_collection)
      .IfChanged("out_of_geometry", std::string(OutOfGeometryName(r.out_of_geometry)),
                 std::string(OutOfGeometryName(d.out_of_geometry)))
      .IfChanged("raw_geometry", r.raw.geometry, d.raw.geometry)
      .IfChanged("raw_pad_map", r.raw.pad_map, d.raw.pad_map)
      .IfChanged("raw_asic_shift", r.raw.asic_shift, d.raw.asic_shift)
      .IfChanged("raw_collection", r.raw.collection, d.raw.collection)
      .IfChanged("raw_daq", std::string(RawLayoutChoiceName(r.raw.layout)),
                 std::string(RawLayoutChoiceName(d.raw.layout)))
      .IfChanged("raw_layer_offset", r.raw.layer_offset, d.raw.layer_offset)
      .IfChanged("skip_corrupt_dif", r.raw.skip_corrupt_dif, d.raw.skip_corrupt_dif)
      .IfChanged("raw_check_run", r.raw.check_run, d.raw.check_run)
      .IfChanged("raw_time_window", r.raw.events.time_window, d.raw.events.time_window)
      .IfChanged("raw_noise_cut", r.raw.events.noise_cut, d.raw.events.noise_cut)
      .IfChanged("raw_layer_cut", r.raw.events.layer_cut, d.raw.events.layer_cut)
      .IfChanged("mask", r.mask, d.mask)
      .IfChanged("raw_builder", std::string(RawBuilderName(r.raw.builder)),
                 std::string(RawBuilderName(d.raw.builder)))
      .IfChanged("trivent_time_win", r.raw.trivent.time_win, d.raw.trivent.time_win)
      .IfChanged("trivent_noise_cut", r.raw.trivent.noise_cut, d.raw.trivent.noise_cut)
      .IfChanged("trivent_layer_cut", r.raw.trivent.layer_cut, d.raw.trivent.layer_cut)
      .IfChanged("trivent_trigger_time", r.raw.trivent.trigger_time,
                 d.raw.trivent.trigger_time);
}

void RecoConfigFlags(const RecoConfig& c, Flags& f) {
  const RecoConfig d;
  f.IfChanged("ht_max_cluster_hits", c.isolation.max_hits, d.isolation.max_hits)
      .IfChanged("ht_isolation_half_window_cm", c.isolation.half_window_cm,
                 d.isolation.half_window_cm)
      .IfChanged("ht_isolation_max_neighbours", c.isolation.max_neighbours,
                 d.isolation.max_neighbours)
      .IfChanged("ht_isolation_dense_hits", c.isolation.dense_neighbour_hits,
                 d.isolation.dense_neighbour_hits)
      .IfChanged("ht_theta_bins", c.hough.n_theta, d.hough.n_theta)
      .IfChanged("ht_rho_bin_cm", c.hough.rho_bin_cm, d.hough.rho_bin_cm)
      .IfChanged("ht_rho_min_cm", c.hough.rho_min_cm, d.hough.rho_min_cm)
      .IfChanged("ht_rho_max_cm", c.hough.rho_max_cm, d.hough.rho_max_cm)
      .IfChanged("ht_min_votes", c.hough.min_votes, d.hough.min_votes)
      .IfChanged("ht_collect_rho_bins", c.hough.collect_rho_bins, d.hough.collect_rho_bins)
      .IfChanged("ht_in_layer_veto", c.hough.in_layer_veto, d.hough.in_layer_veto)
      .IfChanged("ht_clean_layers", c.cleaning.layer_window, d.cleaning.layer_window)
      .IfChanged("ht_clean_min_neighbours", c.cleaning.min_neighbours, d.cleaning.min_neighbours)
      .IfChanged("ht_clean_same_layer", c.cleaning.count_same_layer, d.cleaning.count_same_layer)
      .IfChanged("ht_min_clusters", c.cleaning.min_clusters, d.cleaning.min_clusters)
      .IfChanged("ht_split", c.split.enabled, d.split.enabled)
      .IfChanged("ht_split_max_gap_layers", c.split.max_gap_layers, d.split.max_gap_layers)
      .IfChanged("ht_split_activity_cm", c.split.activity_radius_cm, d.split.activity_radius_cm)
      .IfChanged("ht_grow", c.growth.enabled, d.growth.enabled)
      .IfChanged("ht_grow_max_cluster_hits", c.growth.max_cluster_hits, d.growth.max_cluster_hits)
      .IfChanged("ht_grow_distance_cm", c.growth.max_distance_cm, d.growth.max_distance_cm)
      .IfChanged("ht_grow_layer_margin", c.growth.layer_margin, d.growth.layer_margin)
      .IfChanged("ht_grow_max_iterations", c.growth.max_iterations, d.growth.max_iterations)
      .IfChanged("ht_trim_distance_cm", c.trim.max_distance_cm, d.trim.max_distance_cm)
      .IfChanged("ht_trim_end_max_hits", c.trim.end_max_hits, d.trim.end_max_hits)
      .IfChanged("ht_trim_end_clusters", c.trim.end_max_clusters, d.trim.end_max_clusters)
      .IfChanged("ht_quality_max_chi2ndf", c.fit.max_chi2ndf, d.fit.max_chi2ndf)
      .IfChanged("ht_incoming_fit_layers", c.observables.incoming_fit_layers,
                 d.observables.incoming_fit_layers)
      .IfChanged("ht_incoming_max_first_layer", c.observables.incoming_max_first_layer,
                 d.observables.incoming_max_first_layer)
      .IfChanged("ht_incoming_max_angle_deg",
                 c.observables.incoming_max_angle_rad * 180 / std::numbers::pi,
                 d.observables.incoming_max_angle_rad * 180 / std::numbers::pi)
      .IfChanged("ht_shower_start_min_hits", c.observables.shower_start_min_hits,
                 d.observables.shower_start_min_hits)
      .IfChanged("ht_shower_start_layers", c.observables.shower_start_layers,
                 d.observables.shower_start_layers);
}

void ShardFlag(const Shard& s, Flags& f) { f.IfChanged("shard", s.ToString(), Shard{}.ToString()); }

}  // namespace

std::string CommandLine(const std::string& binary, const std::string& command,
                        const FlagList& flags) {
  std::string line = binary + " " + command;
  for (const auto& [flag, value] : flags) line += " --" + flag + "=" + value;
  return line;
}

FlagList SimulateFlags(const SimulateOptions& o) {
  const SimulateOptions d;
  const SimConfig& s = o.sim;
  const SimConfig m = SimConfigForModel(s.cascade.model);  // the model's defaults
  Flags f;
  f.Always("particle", s.beam.particle)
      .Always("energy", s.beam.energy_gev)
      .Always("events", o.events)
      .Always("seed", s.seed)
      .Always("run", s.run)
      .Always("output", o.output)
      .Always("threads", o.threads)
      .IfChanged("truth", o.truth, d.truth)
      .IfChanged("first_event", o.first_event, d.first_event)
      .IfChanged("efficiency", s.digitizer.efficiency, m.digitizer.efficiency)
      .IfChanged("layer_efficiency", FormatLayerEfficiencies(s.digitizer.layer_efficiency),
                 FormatLayerEfficiencies(m.digitizer.layer_efficiency))
      .IfChanged("dead_asics", FormatDeadAsics(s.digitizer.dead_asics),
                 FormatDeadAsics(m.digitizer.dead_asics))
      .IfChanged("model", s.cascade.model, d.sim.cascade.model);
  // Unset is the detector centre, the flags' default.
  f.Unrendered("the model's beam spot", m.beam.x_cm.has_value() || m.beam.y_cm.has_value(),
               false);
  if (s.beam.x_cm) f.Always("beam_x", *s.beam.x_cm);
  if (s.beam.y_cm) f.Always("beam_y", *s.beam.y_cm);
  f.IfChanged("beam_sigma", s.beam.sigma_cm, m.beam.sigma_cm)
      .IfChanged("beam_theta_deg", s.beam.theta_deg, m.beam.theta_deg)
      .IfChanged("beam_phi_deg", s.beam.phi_deg, m.beam.phi_deg)
      .IfChanged("front_absorber_layers", s.beam.front_absorber_layers,
                 m.beam.front_absorber_layers)
      .IfChanged("mip_multiplicity", s.digitizer.mip_multiplicity, m.digitizer.mip_multiplicity)
      .IfChanged("noise_hits", s.digitizer.noise_hits_per_event, m.digitizer.noise_hits_per_event)
      .IfChanged("charge_mean_pc", s.digitizer.charge_mean_pc, m.digitizer.charge_mean_pc)
      .IfChanged("polya_shape", s.digitizer.polya_shape, m.digitizer.polya_shape)
      .IfChanged("beam_gain_loss", s.digitizer.beam_gain_loss, m.digitizer.beam_gain_loss)
      .IfChanged("beam_gain_radius_cm", s.digitizer.beam_gain_radius_cm,
                 m.digitizer.beam_gain_radius_cm)
      .IfChanged("multiplicity_scale", s.cascade.multiplicity_scale, m.cascade.multiplicity_scale)
      .IfChanged("pt_scale", s.cascade.pt_scale, m.cascade.pt_scale)
      .IfChanged("elastic_scale", s.cascade.elastic_scale, m.cascade.elastic_scale)
      .IfChanged("em_scale", s.cascade.em_track_length_scale, m.cascade.em_track_length_scale)
      .IfChanged("em_moliere_scale", s.cascade.em_moliere_scale, m.cascade.em_moliere_scale)
      .IfChanged("photonuclear", s.cascade.photonuclear, m.cascade.photonuclear);
  GeometryFlags(o.geometry, f);
  return std::move(f).list();
}

FlagList RecoFlags(const RecoOptions& o) {
  const RecoOptions d;
  Flags f;
  f.Always("input", Join(o.inputs)).Always("features", o.features);
  if (!o.tracks.empty()) f.Always("tracks", o.tracks);
  f.Always("threads", o.threads)
      .IfChanged("batch_events", o.batch_events, d.batch_events)
      .IfChanged("max_event_hits", o.max_event_hits, d.max_event_hits)
      .IfChanged("logbook_energy", o.logbook_energy_gev, d.logbook_energy_gev)
      .IfChanged("logbook_particle", o.logbook_particle, d.logbook_particle)
      .IfChanged("simd", o.simd, d.simd);
  ShardFlag(o.shard, f);
  GeometryFlags(o.geometry, f);
  ReaderFlags(o.reader, f);
  RecoConfigFlags(o.config, f);
  return std::move(f).list();
}

FlagList EffmapFlags(const EffmapOptions& o) {
  const EffmapOptions d;
  const EfficiencyConfig& e = o.efficiency;
  Flags f;
  f.Always("input", Join(o.inputs)).Always("output_dir", o.output_dir);
  if (!e.dead_asics.empty()) f.Always("dead_asics", FormatDeadAsics(e.dead_asics));
  f.Always("threads", o.threads).IfChanged("batch_events", o.batch_events, d.batch_events);
  std::vector<std::string> layers;
  for (const int k : e.dead_layers) layers.push_back(std::to_string(k));
  if (!layers.empty()) f.Always("dead_layers", Join(layers));
  f.IfChanged("eff_radius_cm", e.search_radius_cm, d.efficiency.search_radius_cm)
      .IfChanged("eff_edge_margin_cm", e.edge_margin_cm, d.efficiency.edge_margin_cm)
      .IfChanged("eff_busy_radius_cm", e.busy_radius_cm, d.efficiency.busy_radius_cm)
      .IfChanged("eff_busy_max_hits", e.busy_max_hits, d.efficiency.busy_max_hits)
      .IfChanged("eff_min_layers_each_side", e.min_layers_each_side,
                 d.efficiency.min_layers_each_side)
      .IfChanged("eff_min_tracks", e.min_tracks, d.efficiency.min_tracks);
  ShardFlag(o.shard, f);
  GeometryFlags(o.geometry, f);
  ReaderFlags(o.reader, f);
  RecoConfigFlags(o.reco, f);
  return std::move(f).list();
}

FlagList CalibrateFlags(const CalibrateOptions& o) {
  const CalibrateOptions d;
  const calib::CalibConfig& c = o.config;
  Flags f;
  f.Always("features", Join(o.features))
      .Always("method", calib::ModelName(c.model))
      .Always("output", o.output)
      .IfChanged("train", calib::SplitName(c.train), calib::SplitName(d.config.train))
      .IfChanged("loss", calib::LossName(c.loss), calib::LossName(d.config.loss))
      .IfChanged("loss_scale", c.loss_scale, d.config.loss_scale)
      .IfChanged("n_scale", c.n_scale, d.config.n_scale)
      .IfChanged("chunk_events", c.chunk_events, d.config.chunk_events)
      .IfChanged("linearity_degree", c.linearity_degree, d.config.linearity_degree)
      .IfChanged("objective", calib::ObjectiveName(c.objective),
                 calib::ObjectiveName(d.config.objective))
      .IfChanged("full_report", o.full_report, d.full_report)
      .Unrendered("the starting values (--start)", c.start, d.config.start)
      .Unrendered("the event selection (--select_*)",
                  calib::SelectionToJson(c.selection, false).dump(),
                  calib::SelectionToJson(d.config.selection, false).dump());
  return std::move(f).list();
}

FlagList ReportFlags(const ReportOptions& o) {
  const ReportOptions d;
  const report::ReportConfig& c = o.config;
  Flags f;
  f.Always("features", Join(o.features))
      .Always("standard", o.standard)
      .Always("ht", o.ht)
      .Always("linearity_correction", o.linearity_correction)
      .Always("output_dir", o.output_dir)
      .Always("threads", c.threads)
      .IfChanged("bootstrap", c.bootstrap, d.config.bootstrap)
      .IfChanged("bootstrap_seed", c.seed, d.config.seed)
      .IfChanged("fit_window_sigmas", c.two_step.window_sigmas, d.config.two_step.window_sigmas)
      .IfChanged("evaluate", std::string(report::EvaluationEventsName(c.evaluate)),
                 std::string(report::EvaluationEventsName(d.config.evaluate)))
      .IfChanged("systematics", c.systematics.enabled, d.config.systematics.enabled);
  return std::move(f).list();
}

FlagList SeparationFlags(const SeparationOptions& o) {
  const SeparationOptions d;
  const report::SeparationConfig& c = o.config;
  std::vector<std::string> energies;
  for (const double e : c.figure_energies_gev) energies.push_back(FormatDouble(e));
  Flags f;
  f.Always("features", Join(o.features))
      .Always("output_dir", o.output_dir)
      .IfChanged("min_tracks", c.min_tracks, d.config.min_tracks)
      .IfChanged("electron_particle", c.electron, d.config.electron)
      .IfChanged("hadron_particle", c.hadron, d.config.hadron);
  if (!energies.empty()) f.Always("separation_energies", Join(energies));
  return std::move(f).list();
}

FlagList CompareFlags(const CompareOptions& o) {
  const report::CompareConfig d;
  const report::CompareConfig& c = o.config;
  Flags f;
  f.Always("samples", o.samples)
      .Always("output_dir", o.output_dir)
      .IfChanged("compare_particle", c.particle, d.particle)
      .IfChanged("compare_nhit_above", c.nhit_above, d.nhit_above)
      .IfChanged("compare_max_tracks", c.max_tracks, d.max_tracks)
      .IfChanged("compare_length_bin", c.length_bin_lambda, d.length_bin_lambda)
      .IfChanged("compare_length_max", c.length_max_lambda, d.length_max_lambda)
      .IfChanged("compare_angle_bin_deg", c.angle_bin_deg, d.angle_bin_deg);
  return std::move(f).list();
}

FlagList DisplayFlags(const DisplayOptions& o) {
  const DisplayOptions d;
  Flags f;
  f.Always("input", o.input)
      .Always("output", o.output)
      .IfChanged("event", o.event, d.event)
      .IfChanged("events", o.events, d.events)
      .IfChanged("format", o.format, d.format);
  GeometryFlags(o.geometry, f);
  ReaderFlags(o.reader, f);
  RecoConfigFlags(o.reco, f);
  return std::move(f).list();
}

}  // namespace sdhcal::app
