// `sdhcal dashboard`: the front page of a results folder (a campaign's, or any folder of
// sdhcal outputs) from what it holds: headline table, key figures, runs, settings and a link to
// every page (report/dashboard.h; the demo writes the same page).
#include <gflags/gflags.h>

#include <cstdio>
#include <string>

#include "report/dashboard.h"
#include "tools/command.h"
#include "tools/common_flags.h"

namespace {
const sdhcal::report::DashboardConfig kDashboard;  // the defaults of the flags below
}  // namespace

DEFINE_string(dashboard_title, kDashboard.title, "Dashboard: the page's title");
DEFINE_string(dashboard_description, kDashboard.description,
              "Dashboard: one paragraph under the title (plain text)");

namespace sdhcal::tools {
namespace {

int RunDashboard() {
  RequireFlag("output_dir", FLAGS_output_dir);
  report::DashboardConfig config;
  config.title = FLAGS_dashboard_title;
  config.description = FLAGS_dashboard_description;
  report::WriteDashboard(FLAGS_output_dir, config);
  std::printf("sdhcal dashboard: %s/index.html\n", FLAGS_output_dir.c_str());
  return 0;
}

}  // namespace

SDHCAL_REGISTER_COMMAND(Command{
    .name = "dashboard",
    .summary = "front page of a results folder: headline, key figures, runs, every page",
    .usage = "sdhcal dashboard --output_dir=DIR [--dashboard_title=T] "
             "[--dashboard_description=TEXT]",
    .flags = Flags({{"output_dir", "dashboard_title", "dashboard_description"}}),
    .run = RunDashboard,
    .order = 95,
});

}  // namespace sdhcal::tools
