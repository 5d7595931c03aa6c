// How glog's messages reach the user: one printable line each, and only the toolkit's own.
#pragma once

namespace sdhcal::tools {

/// Routes glog's messages (after --minloglevel) to stderr as plain lines made printable
/// (core/printable.h). A library's messages (Ceres logs through glog too: "Covariance matrix
/// is near rank deficient ...") are shown only with --v=1: the toolkit reports those failures
/// in its own words, and a library line before the error would break the one-line promise.
/// Call once, after gflags has parsed the command line. No log file is ever written.
void RouteLogLines();

}  // namespace sdhcal::tools
