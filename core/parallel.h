// Deterministic parallel loops: work is split by index, so results do not depend on the
// number of threads as long as each index writes only its own output slot.
#pragma once

#include <algorithm>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace sdhcal {

/// The largest --threads value accepted (more workers than this is a typo, not a machine).
inline constexpr int kMaxThreads = 1024;

/// Number of worker threads to use for a --threads value: 0 means all cores, 1 … kMaxThreads
/// that many. Throws std::invalid_argument naming --threads for anything else.
inline int ResolveThreads(int requested) {
  if (requested < 0 || requested > kMaxThreads) {
    throw std::invalid_argument("threads (--threads) must be in 0 … " +
                                std::to_string(kMaxThreads) + " (0 = all cores), got " +
                                std::to_string(requested));
  }
  if (requested > 0) return requested;
  unsigned hc = std::thread::hardware_concurrency();
  return hc == 0 ? 1 : static_cast<int>(hc);
}

/// Calls fn(index, worker) for index in [0, n) on `threads` workers (worker in [0, threads)).
/// Indices are handed out in contiguous blocks; the first exception thrown is rethrown.
inline void ParallelFor(size_t n, int threads,
                        const std::function<void(size_t index, int worker)>& fn) {
  threads = std::max(1, std::min<int>(threads, static_cast<int>(n == 0 ? 1 : n)));
  if (threads == 1) {
    for (size_t i = 0; i < n; ++i) fn(i, 0);
    return;
  }
  std::exception_ptr error;
  std::mutex error_mutex;
  std::vector<std::thread> pool;
  const size_t block = (n + threads - 1) / threads;
  for (int w = 0; w < threads; ++w) {
    pool.emplace_back([&, w] {
      const size_t begin = w * block, end = std::min(n, begin + block);
      try {
        for (size_t i = begin; i < end; ++i) fn(i, w);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
    });
  }
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace sdhcal
