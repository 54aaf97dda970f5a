// compare_records: tolerances at their boundary, kinds of values, key paths, and bases compared
// as subspaces (the projector of a non-orthonormal basis is that of its span).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "record_compare.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_record_compare {

namespace {
using moro::cli::compare_records;
using moro::cli::Tolerance;
using json = nlohmann::ordered_json;

size_t count(const char* want, const char* got, Tolerance tol = {}) {
  return compare_records(json::parse(want), json::parse(got), tol).size();
}

TEST(RecordCompare, NumbersWithinAtolPlusRtolTimesWant) {
  EXPECT_EQ(count(R"({"x":1})", R"({"x":1.5})", {0.5, 0}), 0u);
  EXPECT_EQ(count(R"({"x":1})", R"({"x":1.5000001})", {0.5, 0}), 1u);
  // 100 * 1e-3 = 0.1 of room on top of atol 0.
  EXPECT_EQ(count(R"({"x":100})", R"({"x":100.09})", {0, 1e-3}), 0u);
  EXPECT_EQ(count(R"({"x":100})", R"({"x":100.11})", {0, 1e-3}), 1u);
  EXPECT_EQ(count(R"({"x":3})", R"({"x":3.0})"), 0u);  // integer and double alike
}

TEST(RecordCompare, KindsAndPaths) {
  EXPECT_EQ(count(R"({"c":null})", R"({"c":0})"), 1u);
  EXPECT_EQ(count(R"({"c":null})", R"({"c":null})"), 0u);
  EXPECT_EQ(count(R"({"b":true})", R"({"b":false})"), 1u);
  EXPECT_EQ(count(R"({"s":"world"})", R"({"s":"world"})"), 0u);
  EXPECT_EQ(count(R"({"s":"world"})", R"({"s":"tool"})"), 1u);
  const auto d = compare_records(json::parse(R"({"f":[{"z":[0,1]},{"z":[0,1]}],"a":1})"),
                                 json::parse(R"({"f":[{"z":[0,1]},{"z":[0,2]}],"b":1})"), {});
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].key, "f[1].z[1]");
  EXPECT_DOUBLE_EQ(*d[0].diff, 1.0);
  EXPECT_EQ(d[1].key, "a");
  EXPECT_STREQ(d[1].missing, "got");
  EXPECT_EQ(d[2].key, "b");
  EXPECT_STREQ(d[2].missing, "want");
  const auto len = compare_records(json::parse(R"({"v":[1,2]})"), json::parse(R"({"v":[1]})"), {});
  ASSERT_EQ(len.size(), 1u);
  EXPECT_EQ(len[0].key, "v");
  EXPECT_FALSE(len[0].diff);
}

TEST(RecordCompare, BasesAreSubspaces) {
  const double s = std::sqrt(0.5);
  // span{e1, e2} in R^3, as an orthonormal basis, rotated by 45 degrees and sign-flipped, and
  // as a non-orthonormal basis.
  const json want = {{"basis", {{1, 0, 0}, {0, 1, 0}}}};
  EXPECT_TRUE(compare_records(want, {{"basis", {{s, s, 0}, {s, -s, 0}}}}, {}).empty());
  EXPECT_TRUE(compare_records(want, {{"basis", {{2, 1, 0}, {1, 1, 0}}}}, {}).empty());
  // span{e1, e3}: another plane; the projectors differ by 1 at (2,2) and (3,3).
  const auto d = compare_records(want, {{"basis", {{1, 0, 0}, {0, 0, -1}}}}, {});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_TRUE(d[0].subspace);
  EXPECT_NEAR(*d[0].diff, 1.0, 1e-12);
  // Another dimension, and the same vectors under a key that is not a basis.
  EXPECT_EQ(compare_records(want, {{"basis", {{1, 0, 0}}}}, {}).size(), 1u);
  EXPECT_EQ(compare_records({{"J", {{1, 0}, {0, 1}}}}, {{"J", {{0, 1}, {1, 0}}}}, {}).size(), 4u);
  EXPECT_TRUE(compare_records({{"basis", json::array()}}, {{"basis", json::array()}}, {}).empty());
}
}  // namespace

}  // namespace unity_test_record_compare
