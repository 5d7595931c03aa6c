// app/command_line.h: the command line the demo prints is rendered from the options struct:
// the files and naming settings always, the rest only when not default, and a setting that
// cannot be written is refused rather than dropped.
#include "app/command_line.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "core/config_text.h"

namespace sdhcal::app {
namespace {

TEST(CommandLineTest, SimulateWritesTheNamingSettingsAndWhatDiffers) {
  SimulateOptions o;
  o.sim.beam.particle = "mu-";
  o.sim.beam.energy_gev = 40;
  o.events = 50;
  o.sim.seed = 112;
  o.sim.run = 111;
  o.output = "runs/mu.h5";
  o.threads = 2;
  EXPECT_EQ(CommandLine("build/sdhcal", "simulate", SimulateFlags(o)),
            "build/sdhcal simulate --particle=mu- --energy=40 --events=50 --seed=112 --run=111 "
            "--output=runs/mu.h5 --threads=2");
  o.sim.digitizer.layer_efficiency = ParseLayerEfficiencies("10:0.80,20:0.9");
  o.sim.digitizer.dead_asics = ParseDeadAsics("15:78");
  o.sim.cascade.model = "high_multiplicity";
  o.geometry.n_layers = 40;
  EXPECT_EQ(CommandLine("sdhcal", "simulate", SimulateFlags(o)),
            "sdhcal simulate --particle=mu- --energy=40 --events=50 --seed=112 --run=111 "
            "--output=runs/mu.h5 --threads=2 --layer_efficiency=10:0.8,20:0.9 "
            "--dead_asics=15:78 --model=high_multiplicity --layers=40");
}

TEST(CommandLineTest, RecoWritesChangedReconstructionSettings) {
  RecoOptions o;
  o.inputs = {"a.h5", "b.h5"};
  o.features = "f.csv";
  EXPECT_EQ(CommandLine("sdhcal", "reco", RecoFlags(o)),
            "sdhcal reco --input=a.h5,b.h5 --features=f.csv --threads=0");
  o.tracks = "t.csv";
  o.config.hough.min_votes = 9;
  o.config.growth.enabled = false;
  o.reader.out_of_geometry = OutOfGeometry::kDrop;
  EXPECT_EQ(CommandLine("sdhcal", "reco", RecoFlags(o)),
            "sdhcal reco --input=a.h5,b.h5 --features=f.csv --tracks=t.csv --threads=0 "
            "--out_of_geometry=drop --ht_min_votes=9 --ht_grow=false");
}

TEST(CommandLineTest, ASettingWithoutAFlagIsRefused) {
  CalibrateOptions o;
  o.features = {"f.csv"};
  o.output = "c.json";
  EXPECT_EQ(CommandLine("sdhcal", "calibrate", CalibrateFlags(o)),
            "sdhcal calibrate --features=f.csv --method=standard --output=c.json");
  o.config.start = {1, 2, 3};
  EXPECT_THROW(CalibrateFlags(o), std::logic_error);
}

}  // namespace
}  // namespace sdhcal::app
