#pragma once
// parallelFor: splits [0, n) into contiguous chunks over `threads` threads (0 = all cores).
#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace bench {

inline int resolveThreads(int threads) { return threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

// The most threads a run or a pool may ask for: 4 x the machine's cores (more only thrash).
inline int maxThreads() { return 4 * resolveThreads(0); }

// Runs `worker` on up to n threads that share one queue of work, and joins them. Threads the
// system cannot start (limits) are left out; when none starts, the worker runs on this thread.
// Never std::terminate for want of a thread.
template <typename F>
void runWorkers(int n, F worker) {
  std::vector<std::thread> pool;
  for (int k = 0; k < n; ++k) {
    try {
      pool.emplace_back(worker);
    } catch (const std::system_error&) {
      break;
    }
  }
  if (pool.empty()) worker();
  for (auto& t : pool) t.join();
}

template <typename F>
void parallelFor(std::size_t n, int threads, F fn) {
  const std::size_t t = std::min<std::size_t>(static_cast<std::size_t>(resolveThreads(threads)), std::max<std::size_t>(n, 1));
  if (t <= 1 || n < 2) {
    if (n) fn(std::size_t{0}, n);
    return;
  }
  std::vector<std::thread> pool;
  std::exception_ptr failure;
  std::mutex m;
  const std::size_t chunk = (n + t - 1) / t;
  for (std::size_t k = 0; k < t; ++k) {
    const std::size_t b = k * chunk, e = std::min(n, b + chunk);
    if (b >= e) break;
    auto body = [&, b, e] {
      try {
        fn(b, e);
      } catch (...) {
        std::lock_guard<std::mutex> lock(m);
        if (!failure) failure = std::current_exception();
      }
    };
    try {
      pool.emplace_back(body);
    } catch (const std::system_error&) {
      body();  // no thread could be started (limits): this chunk runs here, the result is the same
    }
  }
  for (auto& th : pool) th.join();
  if (failure) std::rethrow_exception(failure);
}

// Like parallelFor, but the threads take blocks of `block` items from a shared counter as they
// finish them, so that uneven costs (a slow region of the input) are shared out. fn(b, e) is
// called once per block; the first exception stops the others and is rethrown here.
template <typename F>
void parallelForBlocks(std::size_t n, int threads, std::size_t block, F fn) {
  block = std::max<std::size_t>(block, 1);
  const std::size_t blocks = (n + block - 1) / block;
  const int t = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(resolveThreads(threads)), std::max<std::size_t>(blocks, 1)));
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex m;
  runWorkers(t, [&] {
    try {
      for (;;) {
        const std::size_t b = next.fetch_add(block);
        if (b >= n) break;
        fn(b, std::min(n, b + block));
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(m);
      if (!failure) failure = std::current_exception();
      next = n;
    }
  });
  if (failure) std::rethrow_exception(failure);
}

}  // namespace bench
