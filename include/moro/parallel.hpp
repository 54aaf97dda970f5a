// Work split over threads and over processes (shards), deterministic either way: the caller
// combines per-chunk results in chunk order (or with an order-free merge), so what it prints
// cannot depend on the thread count or on how many shards a run was cut into.
#pragma once

#include <functional>
#include <string>
#include <utility>

namespace moro {

// The number of threads "all cores" means here: the CPUs this process may run on (its affinity
// mask, as taskset or a Slurm allocation set it), at least 1.
int default_threads();

// Calls work(worker, begin, end) for consecutive chunks [begin, end) of [0, count), each at most
// `chunk` long, on `threads` threads (the calling thread is worker 0; workers 0..threads-1).
// Chunks are handed out in order as workers become free, so which worker gets which chunk varies
// between runs. If a call throws, no new chunks start and the first exception is rethrown after
// every thread has ended. threads <= 1 runs everything on the calling thread, in order.
void parallel_chunks(long long count, long long chunk, int threads,
                     const std::function<void(int worker, long long begin, long long end)>& work);

// Part K of N (1 <= K <= N) of a run cut into N disjoint parts; 1/1 is the whole run.
struct Shard {
  long long k = 1, n = 1;
  bool whole() const { return n == 1; }
  std::string text() const { return std::to_string(k) + "/" + std::to_string(n); }
};
// Parses "K/N" (integers, 1 <= K <= N <= 1e6). Throws std::invalid_argument
// "expected K/N with 1 <= K <= N, got '...'".
Shard parse_shard(const std::string& text);
// The items [begin, end) of `total` that shard s owns: [floor((k-1) total / n), floor(k total / n)).
// Every item belongs to exactly one shard; sizes differ by at most one.
std::pair<long long, long long> shard_range(long long total, const Shard& s);

}  // namespace moro
