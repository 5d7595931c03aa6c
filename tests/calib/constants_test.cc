#include "calib/constants.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "calib/calibrator.h"
#include "io/input_error.h"
#include "calib/synthetic_features.h"

namespace sdhcal::calib {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("sdhcal_constants_test_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

CalibrationConstants Fitted(EnergyModel model) {
  testing::SyntheticConfig sc;
  sc.model = model;
  sc.params = model == EnergyModel::kStandard ? testing::TrueStandard() : testing::TrueHt();
  sc.events = 4000;
  CalibConfig config = CalibConfig::Paper();
  config.model = model;
  config.selection.particle = "pi-";
  config.loss = LossKind::kHuber;
  config.loss_scale = 1.5;
  config.selection.max_shower_start = 25;
  return Calibrate(testing::MakeSyntheticTable(sc), config).constants;
}

TEST(ConstantsTest, JsonRoundTripsExactly) {
  for (EnergyModel model : {EnergyModel::kStandard, EnergyModel::kHtWeighted}) {
    const CalibrationConstants c = Fitted(model);
    const std::string path = TempPath(ModelName(model) + ".json");
    WriteConstantsJson(path, c);
    const CalibrationConstants r = ReadConstantsJson(path);
    EXPECT_EQ(r.model, c.model);
    EXPECT_EQ(r.names, c.names);
    EXPECT_EQ(r.values, c.values);  // bit-exact
    EXPECT_EQ(r.errors, c.errors);
    EXPECT_EQ(r.covariance, c.covariance);
    EXPECT_EQ(r.n_scale, c.n_scale);
    EXPECT_EQ(r.chi2, c.chi2);
    EXPECT_EQ(r.ndf, c.ndf);
    EXPECT_EQ(r.events_training, c.events_training);
    EXPECT_EQ(r.train, c.train);
    EXPECT_EQ(r.selection.particle, "pi-");
    EXPECT_EQ(r.selection.max_track_hit_fraction, c.selection.max_track_hit_fraction);
    EXPECT_EQ(r.selection.max_shower_start, 25);
    EXPECT_EQ(r.loss, LossKind::kHuber);
    EXPECT_EQ(r.loss_scale, 1.5);
    EXPECT_EQ(r.energies_gev, c.energies_gev);
    EXPECT_EQ(r.termination, c.termination);
    // Writing what was read gives the same bytes.
    EXPECT_EQ(ConstantsToJsonText(r), ConstantsToJsonText(c));
    std::filesystem::remove(path);
  }
}

void ExpectError(const std::string& text, const std::string& want) {
  try {
    ConstantsFromJsonText(text, "c.json");
    ADD_FAILURE() << "no error, wanted " << want;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(want), std::string::npos)
        << e.what() << " | wanted: " << want;
    EXPECT_EQ(std::string(e.what()).rfind("c.json:", 0), 0u) << e.what();
  }
}

TEST(ConstantsTest, MalformedJsonNamesFileAndLocation) {
  const std::string good = ConstantsToJsonText(Fitted(EnergyModel::kStandard));
  ExpectError("{\n  \"format\": \"sdhcal-calibration\",\n  oops\n}", "c.json:3: invalid JSON");
  ExpectError("[]", "c.json: /: expected an object");
  auto edit = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const auto pos = s.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    return s.replace(pos, from.size(), to);
  };
  ExpectError(edit("\"model\": \"standard\"", "\"model\": \"linear\""), "/model: unknown energy model");
  ExpectError(edit("\"n_scale\": 0.001", "\"n_scale\": \"big\""), "/n_scale: expected a number");
  ExpectError(edit("\"alpha1\"", "\"alpha7\""), "/parameters/alpha7: unknown parameter");
  ExpectError(edit("\"training\": \"even\"", "\"training\": \"half\""), "/training: unknown training split");
  ExpectError(edit("\"version\": 1", "\"version\": 2"), "/version: unsupported version");
  ExpectError(edit("\"min_tracks\": 1", "\"min_tracks\": true"), "/selection: key 'min_tracks'");
  // The HT model needs its 10th parameter.
  ExpectError(edit("\"model\": \"standard\"", "\"model\": \"ht\""), "/parameters/c: missing");
  EXPECT_THROW(ReadConstantsJson(TempPath("absent.json")), InputError);
}

TEST(SelectionTest, CutsDoWhatTheySay) {
  EventSelection s;
  SelectionFilter filter(s, {});
  EventFeatures f;
  f.energy_gev = 20;
  f.nhit = 300;
  f.n1 = 300;
  f.nht = 30;
  f.nht1 = 30;
  f.ntracks = 2;
  f.shower_start = 4;
  EXPECT_TRUE(filter.Pass(f));
  EventFeatures g = f;
  g.ntracks = 0;
  EXPECT_FALSE(filter.Pass(g));  // no track: electron-like
  g = f;
  g.shower_start = -1;
  EXPECT_FALSE(filter.Pass(g));  // no shower: muon-like
  g = f;
  g.nht = g.nht1 = 250;
  EXPECT_FALSE(filter.Pass(g));  // mostly track hits: muon-like
  g = f;
  g.shower_start = 30;
  EXPECT_TRUE(filter.Pass(g));
  EventSelection contained;
  contained.max_shower_start = 20;
  EXPECT_FALSE(SelectionFilter(contained, {}).Pass(g));  // starts after layer 20
  g = f;
  g.energy_gev = 0;
  EXPECT_FALSE(filter.Pass(g));
  s.particle = "e-";
  EXPECT_FALSE(SelectionFilter(s, {}).Pass(f));
  EXPECT_TRUE(InTraining(TrainingSplit::kEven, 4));
  EXPECT_FALSE(InEvaluation(TrainingSplit::kEven, 4));
  EXPECT_TRUE(InEvaluation(TrainingSplit::kAll, 4));
  EXPECT_THROW(ParseSplit("half"), std::invalid_argument);
}

}  // namespace
}  // namespace sdhcal::calib
