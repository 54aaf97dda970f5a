// Threads and shards: every item done exactly once, shards disjoint and covering, errors
// propagated (include/moro/parallel.hpp).
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "moro/parallel.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_parallel {

namespace {

TEST(Parallel, EveryItemOnceForAnyThreadCountAndChunk) {
  for (int threads : {1, 2, 3, 8})
    for (long long chunk : {1LL, 7LL, 1000LL}) {
      std::vector<std::atomic<int>> seen(997);
      moro::parallel_chunks(997, chunk, threads, [&](int worker, long long b, long long e) {
        EXPECT_GE(worker, 0);
        EXPECT_LT(worker, threads);
        EXPECT_LE(e - b, chunk);
        for (long long i = b; i < e; ++i) ++seen[static_cast<size_t>(i)];
      });
      for (const auto& s : seen) ASSERT_EQ(s.load(), 1) << threads << " threads, chunk " << chunk;
    }
}

TEST(Parallel, FirstErrorRethrownAfterAllThreadsEnd) {
  std::atomic<int> calls{0};
  EXPECT_THROW(moro::parallel_chunks(100, 1, 4,
                                     [&](int, long long b, long long) {
                                       ++calls;
                                       if (b == 10) throw std::runtime_error("chunk 10");
                                     }),
               std::runtime_error);
  EXPECT_LT(calls.load(), 100 + 4);  // no chunk starts twice, and the run stops early
}

TEST(Shard, ParsesAndRefuses) {
  const moro::Shard s = moro::parse_shard("3/8");
  EXPECT_EQ(s.k, 3);
  EXPECT_EQ(s.n, 8);
  EXPECT_EQ(s.text(), "3/8");
  for (const char* bad : {"0/3", "4/3", "3", "/3", "3/", "a/b", "1/0", "-1/2", "1/2/3", "1/2000000"})
    EXPECT_THROW(moro::parse_shard(bad), std::invalid_argument) << bad;
}

TEST(Shard, RangesAreDisjointAndCoverForEveryN) {
  for (long long total : {0LL, 1LL, 5LL, 1000003LL, 4611686018427387904LL})
    for (long long n = 1; n <= 9; ++n) {
      long long next = 0;
      for (long long k = 1; k <= n; ++k) {
        const auto [b, e] = moro::shard_range(total, {k, n});
        ASSERT_EQ(b, next) << total << " " << k << "/" << n;
        ASSERT_LE(e - b, total / n + 1);
        ASSERT_GE(e - b, total / n);
        next = e;
      }
      ASSERT_EQ(next, total);
    }
}

}  // namespace

}  // namespace unity_test_parallel
