#include "io/tracks_csv.h"
#include "reco/track_record.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

#include "io/input_error.h"

namespace sdhcal {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("sdhcal_tracks_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

TEST(TracksCsv, RoundTripsEveryColumnExactly) {
  Track t;
  t.n_clusters = 48;
  t.n_hits = 81;
  t.first_layer = 0;
  t.last_layer = 47;
  t.theta = 1.5707963267948966;
  t.rho_cm = 12.5;
  t.theta_p = 1.6022122533307945;
  t.rho_p_cm = -3.5;
  t.length_cm = 122.81570000000001;
  t.length_lambda = 5.6;
  t.angle_rad = 0.1;
  t.fit.x = {1.0, 0.1, 3.3, 46, true};
  t.fit.y = {1.0, 0.1, 0.0, 0, true};  // ndf = 0: χ²/ndf is infinite
  t.quality = true;
  const std::string path = TempPath("a.csv");
  {
    TracksWriter w(path);
    w.Write(MakeTrackRecord(3, 17, 0, t));
    t.quality = false;
    w.Write(MakeTrackRecord(3, 18, 1, t));
    w.Close();
  }
  std::vector<TrackRecord> rows;
  ReadTracks(path, [&](const TrackRecord& r) { rows.push_back(r); });
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].event, 17u);
  EXPECT_EQ(rows[0].nclusters, 48);
  EXPECT_EQ(rows[0].length_cm, 122.81570000000001);
  EXPECT_EQ(rows[0].rho_p, -3.5);
  EXPECT_NEAR(rows[0].angle_deg, 0.1 * 180 / M_PI, 1e-12);
  EXPECT_NEAR(rows[0].chi2ndf_x, 3.3 / 46, 1e-15);
  EXPECT_TRUE(std::isinf(rows[0].chi2ndf_y));
  EXPECT_TRUE(rows[0].quality);
  EXPECT_FALSE(rows[1].quality);
  EXPECT_EQ(rows[1].track, 1);
  EXPECT_EQ(rows[0], MakeTrackRecord(3, 17, 0, [&] { Track q = t; q.quality = true; return q; }()));
  std::ifstream in(path);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header,
            "run,event,track,nclusters,nhits,first_layer,last_layer,theta,rho,theta_p,rho_p,"
            "length_cm,length_lambda,angle_deg,chi2ndf_x,chi2ndf_y,quality");
  std::filesystem::remove(path);
}

TEST(TracksCsv, MalformedFilesNameTheLine) {
  const std::string path = TempPath("bad.csv");
  {
    std::ofstream out(path);
    out << "run,event,track,nclusters,nhits,first_layer,last_layer,theta,rho,theta_p,rho_p,"
           "length_cm,length_lambda,angle_deg,chi2ndf_x,chi2ndf_y,quality\n";
    out << "1,2,0,7,9,0,6,1.5,2,1.5,3,10,0.5,1,0.5,0.5,1\n";
    out << "1,2,1,7,x,0,6,1.5,2,1.5,3,10,0.5,1,0.5,0.5,1\n";
  }
  try {
    ReadTracks(path, [](const TrackRecord&) {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":3: column 'nhits'"), std::string::npos) << e.what();
  }
  {
    std::ofstream out(path);
    out << "run,event\n";
  }
  EXPECT_THROW(ReadTracks(path, [](const TrackRecord&) {}), InputError);
  std::filesystem::remove(path);
  EXPECT_THROW(ReadTracks(path, [](const TrackRecord&) {}), InputError);
}

TEST(TracksCsv, UnclosedWriterLeavesNothing) {
  const std::string path = TempPath("unclosed.csv");
  { TracksWriter w(path); }
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace sdhcal
