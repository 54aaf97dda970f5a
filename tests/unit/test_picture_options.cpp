// moro-cli's side of pictures (src/cli/picture.hpp): the format from the file name, --size, and
// draw_map running the helper moro-cli-map (built next to moro-cli, one folder above this test)
// and turning its failures into moro-cli's errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "errors.hpp"
#include "picture.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_picture_options {

namespace {
using moro::cli::draw_map;
using moro::cli::parse_picture_size;
using moro::cli::picture_format;
using moro::cli::PictureOptions;

TEST(PictureOptions, FormatIsTheExtensionInAnyCase) {
  EXPECT_EQ(picture_format("map.png"), "png");
  EXPECT_EQ(picture_format("out/Map.SVG"), "svg");
  EXPECT_EQ(picture_format("a.b.Pdf"), "pdf");
  EXPECT_EQ(picture_format("map.csv"), "");
  EXPECT_EQ(picture_format("png"), "");
  EXPECT_EQ(picture_format("maps.png/grid"), "");
  EXPECT_EQ(picture_format("-"), "");
}

TEST(PictureOptions, SizeIsWxHEachFrom100To10000) {
  PictureOptions o;
  parse_picture_size("640x480", o);
  EXPECT_EQ(o.width, 640);
  EXPECT_EQ(o.height, 480);
  parse_picture_size("100x10000", o);
  EXPECT_EQ(o.width, 100);
  EXPECT_EQ(o.height, 10000);
  for (const char* bad : {"99x600", "800x10001", "800", "800x", "x600", "800X600", "8e2x600",
                          "-800x600", "800x600x2", " 800x600", "", "0x0"}) {
    try {
      parse_picture_size(bad, o);
      ADD_FAILURE() << "accepted --size=" << bad;
    } catch (const moro::cli::UsageError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind("--size: expected WxH", 0), 0u) << m;
      EXPECT_NE(m.find(std::string("got '") + bad + "'"), std::string::npos) << m;
    }
  }
}

// The build folder: this test runs as BUILD/tests/moro_unit_tests, the helper is
// BUILD/moro-cli-map.
std::string build_dir() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  std::string exe(buf, n > 0 ? static_cast<size_t>(n) : 0);
  exe = exe.substr(0, exe.rfind('/'));
  return exe.substr(0, exe.rfind('/'));
}

struct HelperDir {
  explicit HelperDir(const std::string& dir) { ::setenv("MORO_CLI_HELPER_DIR", dir.c_str(), 1); }
  ~HelperDir() { ::unsetenv("MORO_CLI_HELPER_DIR"); }
};

std::string message_of(const std::string& doc, const PictureOptions& o, bool* usage = nullptr) {
  try {
    draw_map(doc, o);
  } catch (const moro::cli::UsageError& e) {
    if (usage) *usage = true;
    return e.what();
  } catch (const std::runtime_error& e) {
    if (usage) *usage = false;
    return e.what();
  }
  return "";
}

const std::string kDoc = R"({"robot": "r", "dof": 2, "over": ["q1", "q2"], "joints": [1, 2],
  "names": ["", ""], "units": ["rad", "rad"], "x": [0, 1], "y": [0, 1], "measure": "rank",
  "task": ["vx", "vy"], "target": "tool", "frame": "world", "q": [0, 0], "rank_max": 2,
  "tolerance": 1e-10, "values": [[1, 2], [2, 2]], "singular_segments": []})";

TEST(PictureOptions, DrawMapRunsTheHelper) {
  const HelperDir env(build_dir());
  ASSERT_EQ(::access((build_dir() + "/moro-cli-map").c_str(), X_OK), 0)
      << "build moro-cli-map (this test runs it)";
  char tmpl[] = "/tmp/moro-draw-map-XXXXXX";
  const std::string dir = ::mkdtemp(tmpl);
  PictureOptions o;
  o.path = dir + "/m.png";
  o.width = 200;
  o.height = 150;
  EXPECT_EQ(message_of(kDoc, o), "");
  std::ifstream f(o.path, std::ios::binary);
  std::string head(8, '\0');
  f.read(head.data(), 8);
  EXPECT_EQ(head, std::string("\x89PNG\r\n\x1a\n", 8));
  std::remove(o.path.c_str());

  // A bad document: exit 5's runtime_error naming the file and the helper's reason, once.
  bool usage = true;
  std::string m = message_of("{\"robot\": 1}", o, &usage);
  EXPECT_FALSE(usage);
  EXPECT_EQ(m.rfind("cannot write " + o.path + ": map document: ", 0), 0u) << m;
  // The helper's bad arguments are moro-cli's usage errors (exit 2).
  o.log_scale = true;
  m = message_of(kDoc, o, &usage);
  EXPECT_TRUE(usage);
  EXPECT_EQ(m.rfind("--log", 0), 0u) << m;
  o.log_scale = false;
  o.path = dir + "/missing/m.png";
  m = message_of(kDoc, o, &usage);
  EXPECT_FALSE(usage);
  EXPECT_EQ(m.rfind("cannot write " + o.path + ": ", 0), 0u) << m;
  EXPECT_EQ(m.find("cannot write", 1), std::string::npos) << m;
  o.path = dir + "/m.gif";
  m = message_of(kDoc, o, &usage);
  EXPECT_TRUE(usage);
  ::rmdir(dir.c_str());
}

TEST(PictureOptions, MissingHelperIsOneClearLine) {
  const HelperDir env("/nonexistent-moro-helpers");
  PictureOptions o;
  o.path = "/tmp/never-written.png";
  const std::string m = message_of(kDoc, o);
  EXPECT_NE(m.find("pictures need the helper moro-cli-map (not found in "
                   "/nonexistent-moro-helpers): build with cairo (libcairo2-dev)"),
            std::string::npos)
      << m;
  EXPECT_EQ(::access(o.path.c_str(), F_OK), -1);
}

}  // namespace

}  // namespace unity_test_picture_options
