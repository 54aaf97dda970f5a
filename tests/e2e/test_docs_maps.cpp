// docs/maps.md stays current: every picture it shows is listed in docs/maps/MANIFEST with the map
// command that draws it and the SHA-256 of the grid that command computes (written by
// scripts/gen_maps.sh). Here each grid is computed again and hashed: a change to the kinematics
// or to the map command that changes a picture's data fails this test until the pictures are
// drawn again. Each PNG is checked to exist at the documented size, and the document to show
// exactly the listed pictures, one per measure for each robot.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "e2e/run_cli.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_docs_maps {

namespace test_docs_maps {

using moro::test::run_cli;

struct Entry {
  std::string picture, sha256;
  std::vector<std::string> args;  // map options, robot paths resolved into the source tree
};

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<Entry> manifest() {
  std::vector<Entry> out;
  for (const std::string& line :
       moro::test::lines(read_file(MORO_SOURCE_DIR "/docs/maps/MANIFEST"))) {
    if (line.empty() || line[0] == '#') continue;
    const size_t a = line.find('|'), b = line.find('|', a + 1);
    EXPECT_NE(b, std::string::npos) << line;
    if (b == std::string::npos) continue;
    Entry e{line.substr(0, a), line.substr(a + 1, b - a - 1), {"map"}};
    std::istringstream words(line.substr(b + 1));
    for (std::string w; words >> w;)
      e.args.push_back(w.rfind("robots/", 0) == 0 ? moro::test::robot(w.substr(7)) : w);
    out.push_back(e);
  }
  return out;
}

std::string sha256(const std::string& text) {
  const std::string file = moro::test::temp_file(text, ".json");
  FILE* p = popen(("sha256sum " + file).c_str(), "r");
  if (!p) return "";
  char digest[65] = {};
  const size_t n = std::fread(digest, 1, 64, p);
  pclose(p);
  return std::string(digest, n);
}

// Width and height from a PNG's IHDR chunk (bytes 16..23, big-endian), or 0x0 if not a PNG.
std::pair<unsigned, unsigned> png_size(const std::string& bytes) {
  if (bytes.size() < 24 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) return {0, 0};
  auto be32 = [&](size_t at) {
    unsigned v = 0;
    for (size_t i = 0; i < 4; ++i) v = v << 8 | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  return {be32(16), be32(20)};
}

TEST(DocsMaps, EveryPictureIsOfTheGridItsCommandComputesNow) {
  const std::vector<Entry> entries = manifest();
  ASSERT_FALSE(entries.empty());
  for (const Entry& e : entries) {
    std::vector<std::string> args = e.args;
    args.push_back("--precision=10");  // as scripts/gen_maps.sh hashes it
    args.push_back("--output=-");
    const auto r = run_cli(args);
    ASSERT_EQ(r.exit_code, 0) << e.picture << ": " << r.err;
    EXPECT_EQ(sha256(r.out), e.sha256)
        << "docs/maps/" << e.picture << " shows a grid the map command no longer computes: run "
        << "scripts/gen_maps.sh and commit the pictures and docs/maps/MANIFEST";
    const auto [w, h] = png_size(read_file(MORO_SOURCE_DIR "/docs/maps/" + e.picture));
    EXPECT_EQ(w, 800u) << e.picture;
    EXPECT_EQ(h, 600u) << e.picture;
  }
}

TEST(DocsMaps, TheDocumentShowsEachListedPictureOncePerMeasureAndRobot) {
  const std::string doc = read_file(MORO_SOURCE_DIR "/docs/maps.md");
  std::multiset<std::string> shown;
  const std::regex image(R"(!\[[^\]]*\]\(maps/([^)]+\.png)\))");
  for (auto it = std::sregex_iterator(doc.begin(), doc.end(), image); it != std::sregex_iterator();
       ++it)
    shown.insert((*it)[1]);
  std::multiset<std::string> listed;
  std::map<std::string, std::set<std::string>> measures;  // robot -> measures drawn
  for (const Entry& e : manifest()) {
    listed.insert(e.picture);
    for (const std::string& a : e.args)
      if (a.rfind("--measure=", 0) == 0)
        measures[e.picture.substr(0, e.picture.find('-'))].insert(a.substr(10));
  }
  EXPECT_EQ(shown, listed) << "docs/maps.md and docs/maps/MANIFEST list different pictures";
  const std::set<std::string> all = {"manipulability", "sigma-min", "inverse-condition",
                                     "condition", "rank"};
  ASSERT_EQ(measures.size(), 2u);  // the Puma 560 and the UR5
  for (const auto& [robot, m] : measures) EXPECT_EQ(m, all) << robot;
}

// The ```sh blocks of docs/maps.md and docs/scaling.md run as written, each block as one shell
// script in a scratch folder with the robots (the shard-and-merge recipes are the tested ones).
void expect_sh_blocks_run(const std::string& doc) {
  std::stringstream ss(read_file(MORO_SOURCE_DIR "/docs/" + doc));
  std::vector<std::string> blocks;
  std::string line, *open = nullptr;
  while (std::getline(ss, line)) {
    if (line.rfind("```", 0) == 0) {
      if (open)
        open = nullptr;
      else if (line == "```sh")
        open = &blocks.emplace_back();
      continue;
    }
    if (open) *open += line + "\n";
  }
  ASSERT_GE(blocks.size(), 1u) << doc;
  char dir[] = "/tmp/moro_docs_XXXXXX";
  ASSERT_TRUE(mkdtemp(dir));
  const std::string cli = moro::test::cli_path();
  ASSERT_EQ(symlink(MORO_SOURCE_DIR "/robots", (std::string(dir) + "/robots").c_str()), 0);
  const std::string setup = std::string("set -e\ncd ") + dir +
                            "\nexport PATH=" + cli.substr(0, cli.rfind('/')) + ":$PATH\n";
  for (const std::string& b : blocks) {
    const std::string script = moro::test::temp_file(setup + b, ".sh");
    const int status = std::system(("sh " + script + " >/dev/null 2>&1").c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "docs/" << doc << " block:\n"
                                                               << b;
  }
  std::system((std::string("rm -rf ") + dir).c_str());
}

TEST(DocsMaps, MapsDocExamplesRun) {
  expect_sh_blocks_run("maps.md");
}
TEST(DocsMaps, ScalingDocExamplesRun) {
  expect_sh_blocks_run("scaling.md");
}

}  // namespace test_docs_maps

}  // namespace unity_test_docs_maps
