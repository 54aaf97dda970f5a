// merge_maps (src/cli/map_merge.hpp): the shards of `moro-cli map --shard=K/N` merge into exactly
// the text one process prints, for N = 1..8 and any order; parts of different maps, and missing
// or repeated shards, are refused by name.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "errors.hpp"
#include "map_document.hpp"
#include "map_merge.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_map_merge {

namespace {

using nlohmann::json;

std::string robot(const std::string& file) {
  return std::string(MORO_SOURCE_DIR) + "/robots/" + file;
}

// Runs `moro-cli map ARGS --output=FILE.json` in process and returns what it wrote.
std::string map_text(std::vector<std::string> args) {
  static int counter = 0;
  const std::string path = "/tmp/moro_test_map_merge_" + std::to_string(::getpid()) + "_" +
                           std::to_string(counter++) + ".json";
  args.insert(args.begin(), "map");
  args.push_back("--output=" + path);
  CLI::App app;
  moro::cli::Registry registry;
  moro::cli::add_map(app, registry);
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  app.parse(reversed);
  registry.at(0).run();
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  std::remove(path.c_str());
  return ss.str();
}

const std::vector<std::string> kPumaMap = {robot("puma560.yaml"), "--over=q2,q3", "--grid=7x9",
                                           "--q=0,0,0,0,0.5,0", "--measure=condition"};

std::vector<std::string> with(std::vector<std::string> a, const std::string& extra) {
  a.push_back(extra);
  return a;
}

TEST(MapMerge, ShardsMergeIntoExactlyTheOneProcessText) {
  std::string whole = map_text(with(kPumaMap, "--threads=2"));
  ASSERT_FALSE(whole.empty());
  ASSERT_EQ(whole.back(), '\n');
  whole.pop_back();
  ASSERT_NE(whole.find("\"singular_segments\":[["), std::string::npos);
  ASSERT_EQ(map_text(with(kPumaMap, "--threads=1")), whole + "\n");
  for (int n = 1; n <= 8; ++n) {
    std::vector<json> docs;
    std::vector<std::string> sources;
    // Given in reverse order: the merge orders them.
    for (int k = n; k >= 1; --k) {
      docs.push_back(json::parse(
          map_text(with(kPumaMap, "--shard=" + std::to_string(k) + "/" + std::to_string(n)))));
      sources.push_back("shard" + std::to_string(k) + ".json:1");
      EXPECT_TRUE(moro::cli::is_map_document(docs.back()));
    }
    EXPECT_EQ(moro::cli::merge_maps(docs, sources, 0), whole) << n << " shards";
  }
  // One unsharded document merges into itself.
  EXPECT_EQ(moro::cli::merge_maps({json::parse(whole)}, {"whole.json:1"}, 0), whole);
}

TEST(MapMerge, PrecisionRoundTrips) {
  const std::vector<std::string> args = with(kPumaMap, "--precision=4");
  std::string whole = map_text(args);
  whole.pop_back();
  const std::vector<json> docs = {json::parse(map_text(with(args, "--shard=2/2"))),
                                  json::parse(map_text(with(args, "--shard=1/2")))};
  EXPECT_EQ(moro::cli::merge_maps(docs, {"a", "b"}, 4), whole);
}

std::string refusal(const std::vector<json>& docs) {
  std::vector<std::string> sources;
  for (size_t i = 0; i < docs.size(); ++i) sources.push_back("doc" + std::to_string(i + 1));
  try {
    moro::cli::merge_maps(docs, sources, 0);
  } catch (const moro::cli::UsageError& e) {
    return e.what();
  } catch (const moro::cli::ConfigError& e) {
    return e.what();
  }
  return "";
}

// The message of the ConfigError (exit 4: a damaged document) merging `docs` throws, "" if none.
std::string damage(const std::vector<json>& docs) {
  std::vector<std::string> sources;
  for (size_t i = 0; i < docs.size(); ++i) sources.push_back("doc" + std::to_string(i + 1));
  try {
    moro::cli::merge_maps(docs, sources, 0);
  } catch (const moro::cli::ConfigError& e) {
    return e.what();
  } catch (const moro::cli::UsageError&) {
  }
  return "";
}

TEST(MapMerge, RefusesPartsThatAreNotOneMap) {
  const std::vector<std::string> small = {robot("planar_2r.yaml"), "--over=q1,q2", "--task=vx,vy",
                                          "--grid=3x5", "--range=-1:1,-1:1"};
  auto shard = [&](const std::string& s, const std::string& extra = "") {
    std::vector<std::string> a = with(small, "--shard=" + s);
    if (!extra.empty()) a.push_back(extra);
    return json::parse(map_text(a));
  };
  const json s12 = shard("1/2"), s22 = shard("2/2"), s13 = shard("1/3");
  EXPECT_EQ(refusal({s12, s22}), "");
  // A missing shard, a repeated one, shards of different cuts.
  EXPECT_NE(refusal({s12}).find("shard 2/2 of the map is missing"), std::string::npos)
      << refusal({s12});
  EXPECT_NE(refusal({s12, s12}).find("given twice"), std::string::npos) << refusal({s12, s12});
  EXPECT_NE(refusal({s13, s22}).find("\"shard\" counts differ"), std::string::npos)
      << refusal({s13, s22});
  // Another measure, another q.
  const json other = shard("2/2", "--measure=rank");
  EXPECT_NE(refusal({s12, other}).find("doc2: not a part of the same map as doc1 (\"measure\""),
            std::string::npos)
      << refusal({s12, other});
  const json moved = shard("2/2", "--q=0,0.5");
  EXPECT_NE(refusal({s12, moved}).find("(\"q\" differs)"), std::string::npos);
  // Rows that do not tile the map as its shards would.
  json bad_rows = s22;
  bad_rows["rows"][0] = 3;
  EXPECT_NE(refusal({s12, bad_rows}).find("rows"), std::string::npos) << refusal({s12, bad_rows});
  // Values and y out of step; not a map at all.
  json short_values = s22;
  short_values["values"].erase(0);
  EXPECT_NE(refusal({s12, short_values}).find("one \"values\" row per \"y\""), std::string::npos);
  EXPECT_NE(refusal({json{{"count", 3}}}).find("expected a map document"), std::string::npos);
  const json whole = json::parse(map_text(small));
  EXPECT_NE(refusal({whole, whole}).find("got 2 maps without \"shard\""), std::string::npos)
      << refusal({whole, whole});
  EXPECT_NE(refusal({whole, s22}).find("\"shard\" counts differ"), std::string::npos)
      << refusal({whole, s22});
  EXPECT_NE(refusal({}).find("got none"), std::string::npos);
}

const std::vector<std::string> kSmall2R = {robot("planar_2r.yaml"), "--over=q1,q2", "--task=vx,vy",
                                           "--grid=3x5", "--range=-1:1,-1:1"};

TEST(MapMerge, RefusesShardsOfAnotherRangeOrGridWhoseRowsTile) {
  // Review 11b, finding 1: rows [0, 5) of one y range and [5, 10) of another used to merge.
  const std::vector<std::string> puma = {robot("puma560.yaml"), "--over=q2,q3",
                                         "--q=0,0,0,0,0.5,0"};
  const std::vector<std::string> grid10 = with(puma, "--grid=10");
  const json a = json::parse(map_text(with(with(grid10, "--range=0:1,-1:0"), "--shard=1/2")));
  const json b = json::parse(map_text(with(with(grid10, "--range=0:1,-3:-2"), "--shard=2/2")));
  EXPECT_NE(refusal({a, b}).find("(\"range\" differs)"), std::string::npos) << refusal({a, b});
  // 10 x 10 rows [0, 5) and 10 x 11 rows [5, 11) tile [0, 11) too.
  const json c = json::parse(map_text(with(with(puma, "--grid=10x10"), "--shard=1/2")));
  const json d = json::parse(map_text(with(with(puma, "--grid=10x11"), "--shard=2/2")));
  EXPECT_NE(refusal({c, d}).find("(\"grid\" differs)"), std::string::npos) << refusal({c, d});
  // The rows' y must be the whole grid's, even where "grid" and "range" agree.
  auto shard = [&](const std::string& k) { return json::parse(map_text(with(kSmall2R, k))); };
  const json s12 = shard("--shard=1/2"), s22 = shard("--shard=2/2");
  EXPECT_EQ(refusal({s12, s22}), "");
  json moved = s22;
  moved["y"][0] = 0.75;  // row 2 of [-1, 1] in 5 points is 0
  EXPECT_NE(refusal({s12, moved}).find("doc2: \"y\" of row 2"), std::string::npos)
      << refusal({s12, moved});
}

TEST(MapMerge, DamagedDocumentIsAConfigErrorAndMessagesHaveNoMergePrefix) {
  auto shard = [&](const std::string& k) { return json::parse(map_text(with(kSmall2R, k))); };
  const json s12 = shard("--shard=1/2"), s22 = shard("--shard=2/2");
  json no_tolerance = s22;
  no_tolerance.erase("tolerance");
  EXPECT_EQ(damage({s12, no_tolerance}), "doc2: expected the map key \"tolerance\", got none");
  json wrong_type = s22;
  wrong_type["rank_max"] = "two";
  EXPECT_EQ(damage({s12, wrong_type}), "doc2: map key \"rank_max\" has the wrong type");
  // Parts that do not belong together stay usage errors; main() adds "merge: " once.
  EXPECT_EQ(damage({s12}), "");
  EXPECT_EQ(refusal({s12}).rfind("shard 2/2 of the map is missing", 0), 0u) << refusal({s12});
}

// Review 11a, M5: the picture's line of fixed joints gives each joint its own unit, from the
// document's "q_units" (read by the helper's reader, src/picture/map_document.cpp).
TEST(MapDocument, FixedJointsAreLabelledWithTheirOwnUnits) {
  // cylindrical_rpp: q1 revolute, q2 and q3 prismatic.
  const std::string cyl =
      map_text({robot("cylindrical_rpp.yaml"), "--over=q1,q2", "--grid=2", "--q=0,0,0.5"});
  EXPECT_EQ(json::parse(cyl)["q_units"], json({"rad", "length", "length"}));
  EXPECT_EQ(moro::picture::fixed_joints_line(moro::picture::parse_map_document(cyl)),
            "q3 = 0.5 (length)");
  // stanford_arm with --deg: q3 (the boom) prismatic among revolute joints in degrees.
  const std::string stanford = map_text(
      {robot("stanford_arm.yaml"), "--over=q1,q2", "--grid=2", "--deg", "--q=0,0,0.5,10,20,30"});
  EXPECT_EQ(json::parse(stanford)["q_units"], json({"deg", "deg", "length", "deg", "deg", "deg"}));
  EXPECT_EQ(moro::picture::fixed_joints_line(moro::picture::parse_map_document(stanford)),
            "q3 = 0.5 (length), q4 = 10 deg, q5 = 20 deg, q6 = 30 deg");
}

}  // namespace

}  // namespace unity_test_map_merge
