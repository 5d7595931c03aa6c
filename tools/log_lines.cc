#include "tools/log_lines.h"

#include <glog/logging.h>

#include <cstdio>
#include <string>
#include <string_view>

#include "core/printable.h"
#include "app/progress.h"

namespace sdhcal::tools {
namespace {

class PrintableLines : public google::LogSink {
 public:
  void send(google::LogSeverity severity, const char* full_filename, const char*, int,
            const google::LogMessageTime&, const char* message, size_t message_len) override {
    if (severity >= google::GLOG_FATAL) return;  // glog prints those itself, then aborts
    if (!FromThisProject(full_filename) && !VLOG_IS_ON(1)) return;
    const std::string line = MessageLine(std::string_view(message, message_len)) + "\n";
    app::ClearProgressLineForMessage();  // else the message would land on the progress line
    std::fwrite(line.data(), 1, line.size(), stderr);
  }

 private:
  // The toolkit is compiled from SDHCAL_SOURCE_ROOT, so its __FILE__ names start there.
  static bool FromThisProject(const char* file) {
    return std::string_view(file).substr(0, sizeof(SDHCAL_SOURCE_ROOT) - 1) == SDHCAL_SOURCE_ROOT;
  }
};

}  // namespace

void RouteLogLines() {
  static PrintableLines sink;
  FLAGS_logtostderr = false;
  FLAGS_alsologtostderr = false;
  FLAGS_stderrthreshold = google::GLOG_FATAL;
  FLAGS_log_prefix = false;
  for (google::LogSeverity s = google::GLOG_INFO; s <= google::GLOG_FATAL; ++s) {
    google::SetLogDestination(s, "");  // no log files
  }
  google::AddLogSink(&sink);
}

}  // namespace sdhcal::tools
