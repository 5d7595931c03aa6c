// A reader that fails must release what it opened. The CSV hits reader leaked its FILE* when
// the header was bad (the constructor threw, so no destructor ran): the CSV fuzzer ran out
// of file descriptors after about a thousand bad inputs. Every reader is opened 300 times on
// a bad file here, and the process must hold as many descriptors afterwards as before.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "io/features_csv.h"
#include "io/input_error.h"
#include "io/tracks_csv.h"
#include "tests/robustness/robust_files.h"

namespace sdhcal::robust {
namespace {

size_t OpenDescriptors() {
  size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator("/proc/self/fd")) ++n;
  return n;
}

void ExpectNoLeak(const std::string& what, const std::function<void()>& fail) {
  SCOPED_TRACE(what);
  const size_t before = OpenDescriptors();
  for (int n = 0; n < 300; ++n) {
    EXPECT_THROW(fail(), InputError);
  }
  EXPECT_EQ(OpenDescriptors(), before);
}

TEST(DescriptorLeakTest, FailingReadersCloseTheirFiles) {
  const fs::path dir = testing::ScratchDir();
  const Geometry geometry;
  const auto read_all = [&](const fs::path& p) {
    auto reader = OpenHitReader(p.string(), geometry);
    Event e;
    while (reader->Next(&e)) {
    }
  };
  testing::WriteText(dir / "header.csv", "event,i,j,bogus\n");
  testing::WriteText(dir / "row.csv", "event,i,j,k,threshold\n0,1,2,3,9\n");
  testing::WriteText(dir / "junk.h5", BinaryJunk());
  testing::WriteText(dir / "junk.slcio", BinaryJunk());
  testing::WriteText(dir / "features.csv", "run,event\n");
  testing::WriteText(dir / "tracks.csv", "run,event\n");
  testing::WriteText(dir / "truth.csv", "run,event\n");
  testing::WriteText(dir / "c.json", "{\"format\": 1}\n");
  ExpectNoLeak("hits CSV, bad header", [&] { read_all(dir / "header.csv"); });
  ExpectNoLeak("hits CSV, bad row", [&] { read_all(dir / "row.csv"); });
  ExpectNoLeak("HDF5", [&] { read_all(dir / "junk.h5"); });
  ExpectNoLeak("slcio", [&] { read_all(dir / "junk.slcio"); });
  ExpectNoLeak("features", [&] { ReadFeatures((dir / "features.csv").string(), nullptr); });
  ExpectNoLeak("tracks", [&] { ReadTracks((dir / "tracks.csv").string(), nullptr); });
  ExpectNoLeak("truth", [&] { ReadTruth((dir / "truth.csv").string(), nullptr); });
  ExpectNoLeak("constants", [&] { calib::ReadConstantsJson((dir / "c.json").string()); });
}

}  // namespace
}  // namespace sdhcal::robust
