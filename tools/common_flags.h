// gflags shared by several sub-commands, and their mapping onto library config structs.
#pragma once

#include <string>
#include <vector>

#include <gflags/gflags.h>

#include "core/geometry.h"
#include "core/shard.h"
#include "io/hit_io.h"
#include "app/inputs.h"
#include "app/progress.h"
#include "app/steps.h"

DECLARE_int32(layers);
DECLARE_double(layer_pitch_cm);
DECLARE_int32(pads_x);
DECLARE_int32(pads_y);
DECLARE_double(pad_pitch_cm);
DECLARE_int32(asic_pads);
DECLARE_double(absorber_cm);
DECLARE_double(lambda_i_cm);
DECLARE_double(x0_cm);
DECLARE_string(thresholds_pc);
DECLARE_int32(threads);
DECLARE_string(lcio_collection);
DECLARE_string(out_of_geometry);
DECLARE_string(raw_geometry);
DECLARE_string(mask);
DECLARE_string(input);
DECLARE_string(output);
DECLARE_string(output_dir);
DECLARE_string(features);
DECLARE_string(time_correction);
DECLARE_string(truth);
DECLARE_int32(batch_events);
DECLARE_int64(events);
DECLARE_uint64(seed);
DECLARE_string(dead_asics);
DECLARE_string(progress);
DECLARE_int32(progress_seconds);

namespace sdhcal::tools {

// The tools are the application layer's command line: its options structs, runs and helpers
// (app/) are used here by their plain names.
using namespace ::sdhcal::app;  // NOLINT(build/namespaces)

/// Defaults that follow from the inputs (issue 33), set before anything reads the flags, so
/// that the outputs' provenance records the values used. With --raw_geometry: without
/// --layers, the layers grow to the table's highest pad plate (+ --raw_layer_offset); with
/// neither --ht_rho_min_cm nor --ht_rho_max_cm, the rho axis is widened by whole bins to
/// cover the detector (CoverDetector; the default axis covers 48 layers unchanged). A flag
/// given explicitly wins. Throws InputError or std::invalid_argument for a bad table or flag.
void DeriveGeometryDefaults();

/// Geometry from the geometry flags (configs/sdhcal2012.flags). Throws std::invalid_argument
/// on inconsistent values (non-positive sizes, > 255 pads or layers, unordered thresholds).
Geometry GeometryFromFlags();

/// The flags of every command that reads hit files.
inline const std::vector<std::string> kHitReaderFlags = {
    "lcio_collection",  "out_of_geometry", "raw_geometry",    "raw_pad_map",
    "raw_asic_shift",   "raw_collection",  "raw_daq",         "raw_layer_offset",
    "skip_corrupt_dif", "raw_check_run",   "raw_time_window", "raw_noise_cut",
    "raw_layer_cut",    "raw_builder",     "trivent_time_win", "trivent_noise_cut",
    "trivent_layer_cut", "trivent_trigger_time"};

/// The flags of every long command: --progress and --progress_seconds.
inline const std::vector<std::string> kProgressFlags = {"progress", "progress_seconds"};

/// Progress display from --progress (auto, always, never; auto looks at whether stderr is a
/// terminal) and --progress_seconds (1 … 86400). Throws std::invalid_argument naming the
/// flag and its valid values. Call it before any work, so a bad value fails at once.
ProgressOptions ProgressOptionsFromFlags();

/// Reader options from --lcio_collection, --out_of_geometry and the raw DAQ flags
/// (std::invalid_argument naming the flag for a bad value).
HitReaderOptions HitReaderOptionsFromFlags();
/// --shard (core/shard.h). Throws std::invalid_argument naming the flag and its range.
Shard ShardFromFlags();

/// app::ReportOutOfGeometry under the --out_of_geometry flag.
void ReportOutOfGeometry(const char* command, const HitReader& reader);

/// A flag that lists files (--input, --features, ...): SplitList, and a list of no file
/// (`--features=,`) is refused naming the flag (issue 35: merge wrote a 0-byte file).
std::vector<std::string> FileList(const std::string& flag, const std::string& value);

/// Throws std::invalid_argument("--name is required") when `value` is empty.
void RequireFlag(const char* name, const std::string& value);

/// The number `text` (all of it); throws std::invalid_argument("WHAT: 'text' is not a number").
double ParseNumber(const std::string& text, const std::string& what);

}  // namespace sdhcal::tools
