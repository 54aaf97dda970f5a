#include "moro/parallel.hpp"

#include <sched.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace moro {

int default_threads() {
  // The CPUs this process may run on (taskset, a Slurm allocation, a container's cpuset), not
  // all of the machine's: more threads than those only take turns.
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
}

void parallel_chunks(long long count, long long chunk, int threads,
                     const std::function<void(int, long long, long long)>& work) {
  if (count <= 0) return;
  chunk = std::max(1LL, chunk);
  const long long chunks = (count + chunk - 1) / chunk;
  threads = static_cast<int>(std::clamp<long long>(threads, 1, chunks));
  if (threads == 1) {
    for (long long b = 0; b < count; b += chunk) work(0, b, std::min(count, b + chunk));
    return;
  }
  std::atomic<long long> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto run = [&](int worker) {
    for (;;) {
      if (failed.load(std::memory_order_relaxed)) return;
      const long long c = next.fetch_add(1, std::memory_order_relaxed);
      if (c >= chunks) return;
      try {
        work(worker, c * chunk, std::min(count, (c + 1) * chunk));
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        failed = true;
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(static_cast<size_t>(threads - 1));
  for (int t = 1; t < threads; ++t) pool.emplace_back(run, t);
  run(0);
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

Shard parse_shard(const std::string& text) {
  const auto fail = [&]() {
    throw std::invalid_argument("expected K/N with 1 <= K <= N (integers, N at most 1000000), got '" +
                                text.substr(0, 40) + "'");
  };
  const size_t slash = text.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == text.size()) fail();
  auto integer = [&](const std::string& s) {
    if (s.size() > 7 || s.find_first_not_of("0123456789") != std::string::npos) fail();
    return std::stoll(s);
  };
  const Shard s{integer(text.substr(0, slash)), integer(text.substr(slash + 1))};
  if (s.k < 1 || s.n < 1 || s.k > s.n || s.n > 1000000) fail();
  return s;
}

std::pair<long long, long long> shard_range(long long total, const Shard& s) {
  // floor(total k / n) without overflow: total = q n + r with r < n <= 1e6, so r k < 1e12.
  const long long q = total / s.n, r = total % s.n;
  const auto at = [&](long long k) { return q * k + r * k / s.n; };
  return {at(s.k - 1), at(s.k)};
}

}  // namespace moro
