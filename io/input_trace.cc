#include "io/input_trace.h"

#include <atomic>
#include <cstdio>
#include <exception>
#include <mutex>

namespace sdhcal {
namespace {

constexpr size_t kBufferBytes = 4096;
std::mutex g_mutex;
char g_while[kBufferBytes] = "";
char g_after[kBufferBytes] = "";
std::atomic<int> g_reading{0};          // traces alive
std::atomic<bool> g_interrupted{false};  // the last trace to end was ended by an exception

}  // namespace

InputTrace::InputTrace(const std::string& path) : exceptions_(std::uncaught_exceptions()) {
  std::lock_guard<std::mutex> lock(g_mutex);
  std::snprintf(g_while, kBufferBytes, " while reading %s", path.c_str());
  std::snprintf(g_after, kBufferBytes, " after reading %s (the last input opened)",
                path.c_str());
  ++g_reading;
  g_interrupted = false;
}

InputTrace::~InputTrace() {
  --g_reading;
  g_interrupted = std::uncaught_exceptions() > exceptions_;
}

const char* OutOfMemoryContext() {
  if (g_reading.load() > 0 || g_interrupted.load()) return g_while;
  return g_after;
}

}  // namespace sdhcal
