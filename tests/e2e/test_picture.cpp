// The picture helper moro-cli-map run directly on small hand-written map documents: files of the
// stated size in each format (PNG header, SVG root, PDF MediaBox, per their specifications), the
// heat map's colours read back from the PNG by Python's standard library (tests/python/
// png_cells.py) against viridis' published end and middle colours, and refusals of bad input
// with one line, the documented exit status and no file left behind.
#include <dirent.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "run_cli.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_picture {

namespace {
using nlohmann::json;

// matplotlib's viridis at 0, 0.5 and 1 (its published table), and the grey of undefined cells
// (docs/cli.md, "Pictures").
const char* kLowest = "#440154";
const char* kMiddle = "#21918c";
const char* kHighest = "#fde725";
const char* kGrey = "#999999";

std::string helper() {
  const std::string cli = moro::test::cli_path();
  return cli.substr(0, cli.rfind('/')) + "/moro-cli-map";
}

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

struct HelperResult {
  int exit_code = -1;
  std::string err;
};

HelperResult run_helper(const std::vector<std::string>& args, const std::string& input) {
  const std::string in = moro::test::temp_file(input, ".json");
  const std::string err = moro::test::temp_file("", ".err");
  std::string cmd = quoted(helper());
  for (const std::string& a : args) cmd += " " + quoted(a);
  cmd += " <" + quoted(in) + " >/dev/null 2>" + quoted(err);
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), slurp(err)};
}

// A fresh empty directory for one test's files.
std::string fresh_dir() {
  char tmpl[] = "/tmp/moro-picture-XXXXXX";
  const char* d = mkdtemp(tmpl);
  return d ? d : "";
}

std::vector<std::string> entries(const std::string& dir) {
  std::vector<std::string> out;
  if (DIR* d = opendir(dir.c_str())) {
    while (const dirent* e = readdir(d))
      if (std::string(e->d_name) != "." && std::string(e->d_name) != "..") out.push_back(e->d_name);
    closedir(d);
  }
  return out;
}

// A well-formed map document with `values` (rows over y) on the given axes.
json document(const json& x, const json& y, const json& values,
              const std::string& measure = "manipulability") {
  return {{"robot", "test_arm"},
          {"dof", 3},
          {"over", {"q1", "q2"}},
          {"joints", {1, 2}},
          {"names", {"base", ""}},
          {"units", {"rad", "rad"}},
          {"x", x},
          {"y", y},
          {"measure", measure},
          {"task", {"vx", "vy"}},
          {"target", "tool"},
          {"frame", "world"},
          {"q", {0, 0, 0.5}},
          {"rank_max", 2},
          {"tolerance", 1e-10},
          {"values", values},
          {"singular_segments", json::array()}};
}

struct Png {
  int width = 0, height = 0;
  std::vector<std::vector<std::string>> cells;  // [row from the top][column from the left]
  std::vector<std::vector<bool>> white;         // a white pixel near the centre (white_radius)
};

// Draws `doc` as a PNG and reads it back with Python: size and the colours at the centres of an
// nx x ny grid over the plot (default: the document's grid, len(x) x len(y)), and, with
// white_radius > 0, whether a white pixel lies within that many pixels of each centre.
Png draw_png(const json& doc, const std::vector<std::string>& extra = {}, int white_radius = 0,
             size_t nx = 0, size_t ny = 0) {
  const std::string dir = fresh_dir();
  const std::string out = dir + "/map.png";
  std::vector<std::string> args{"--output=" + out, "--format=png"};
  args.insert(args.end(), extra.begin(), extra.end());
  const HelperResult r = run_helper(args, doc.dump());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const std::string cmd = std::string(MORO_PYTHON3) + " " +
                          quoted(std::string(MORO_SOURCE_DIR) + "/tests/python/png_cells.py") +
                          " " + quoted(out) + " " + std::to_string(nx ? nx : doc["x"].size()) +
                          " " + std::to_string(ny ? ny : doc["y"].size()) +
                          (white_radius > 0 ? " " + std::to_string(white_radius) : "");
  FILE* p = popen(cmd.c_str(), "r");
  std::string text;
  char buf[4096];
  for (size_t n; p && (n = fread(buf, 1, sizeof buf, p)) > 0;) text.append(buf, n);
  const int status = p ? pclose(p) : -1;
  EXPECT_EQ(status, 0) << "python (needed by this test) failed: " << cmd;
  std::remove(out.c_str());
  rmdir(dir.c_str());
  const json j = json::parse(text, nullptr, false);
  if (j.is_discarded()) return {};
  Png png{j["width"], j["height"], j["cells"].get<std::vector<std::vector<std::string>>>(), {}};
  if (j.contains("white")) png.white = j["white"].get<std::vector<std::vector<bool>>>();
  return png;
}

// Each channel of colour `got` within 2 of `want` (both "#rrggbb").
::testing::AssertionResult near(const std::string& got, const std::string& want) {
  if (got.size() != 7 || got[0] != '#') return ::testing::AssertionFailure() << "got " << got;
  for (int k = 0; k < 3; ++k) {
    const long a = std::stol(got.substr(1 + 2 * k, 2), nullptr, 16);
    const long b = std::stol(want.substr(1 + 2 * k, 2), nullptr, 16);
    if (std::labs(a - b) > 2) return ::testing::AssertionFailure() << got << " is not " << want;
  }
  return ::testing::AssertionSuccess();
}

const json kAxis3 = {0, 1, 2};
const json kValues3 = {{0, 1, 2}, {3, nullptr, 5}, {6, 7, 8}};  // values[i][j] at (x[j], y[i])

TEST(Picture, PngCellsHaveViridisEndsAndGreyWhereUndefined) {
  // y ascends upwards: row i = 0 is the bottom one, so value 0 is at the bottom left.
  const Png png = draw_png(document(kAxis3, kAxis3, kValues3), {"--size=400x300"});
  EXPECT_EQ(png.width, 400);
  EXPECT_EQ(png.height, 300);
  ASSERT_EQ(png.cells.size(), 3u);
  EXPECT_TRUE(near(png.cells[2][0], kLowest));
  EXPECT_TRUE(near(png.cells[0][2], kHighest));
  EXPECT_TRUE(near(png.cells[1][1], kGrey));
}

TEST(Picture, DescendingAxesPutCellsWhereTheirValuesAre) {
  // x descending: x[0] = 2 is the rightmost column, so value 0 is at the bottom right.
  Png png = draw_png(document({2, 1, 0}, kAxis3, kValues3), {"--size=400x300"});
  ASSERT_EQ(png.cells.size(), 3u);
  EXPECT_TRUE(near(png.cells[2][2], kLowest));
  EXPECT_TRUE(near(png.cells[0][0], kHighest));
  // y descending: y[0] = 2 is the top row, so value 0 is at the top left.
  png = draw_png(document(kAxis3, {2, 1, 0}, kValues3), {"--size=400x300"});
  ASSERT_EQ(png.cells.size(), 3u);
  EXPECT_TRUE(near(png.cells[0][0], kLowest));
  EXPECT_TRUE(near(png.cells[2][2], kHighest));
}

TEST(Picture, AxesSpanTheRangeWithHalfCellsAtTheBorders) {
  // x = 0, 1, 2 over a plot of [0, 2]: the cells are [0, 0.5], [0.5, 1.5], [1.5, 2], so the
  // middle (grey, undefined) cell holds 25%..75% of the width. Sampled at 20 columns (centres
  // at 2.5%, 7.5%, ...): columns 5..14 (27.5%..72.5%) grey, 4 and 15 not. With whole border
  // cells beyond the range (the plot [-0.5, 2.5]), columns 5 and 14 would be outer cells.
  const Png png = draw_png(document(kAxis3, kAxis3, kValues3), {"--size=400x300"}, 0, 20, 3);
  ASSERT_EQ(png.cells.size(), 3u);
  ASSERT_EQ(png.cells[1].size(), 20u);
  for (size_t c = 5; c <= 14; ++c) EXPECT_TRUE(near(png.cells[1][c], kGrey)) << c;
  EXPECT_FALSE(near(png.cells[1][4], kGrey));
  EXPECT_FALSE(near(png.cells[1][15], kGrey));
}

TEST(Picture, ConstantMapIsTheMiddleColour) {
  const Png png = draw_png(document({0, 1}, {0, 1}, {{0.5, 0.5}, {0.5, 0.5}}), {"--size=400x300"});
  ASSERT_EQ(png.cells.size(), 2u);
  for (const auto& row : png.cells)
    for (const std::string& c : row) EXPECT_TRUE(near(c, kMiddle));
}

TEST(Picture, LogScaleShowsValuesAtMostZeroAsTheLowest) {
  // log10: 1 -> 0 and 100 -> 2 are the ends, 10 -> 1 the middle; 0 has no logarithm.
  const Png png =
      draw_png(document({0, 1}, {0, 1}, {{0, 1}, {10, 100}}), {"--size=400x300", "--log"});
  ASSERT_EQ(png.cells.size(), 2u);
  EXPECT_TRUE(near(png.cells[1][0], kLowest));   // 0
  EXPECT_TRUE(near(png.cells[1][1], kLowest));   // 1
  EXPECT_TRUE(near(png.cells[0][0], kMiddle));   // 10
  EXPECT_TRUE(near(png.cells[0][1], kHighest));  // 100
}

TEST(Picture, RankGetsOneColourPerRankPresent) {
  const Png png = draw_png(document({0, 1}, {0, 1}, {{1, 2}, {2, 2}}, "rank"), {"--size=400x300"});
  ASSERT_EQ(png.cells.size(), 2u);
  EXPECT_TRUE(near(png.cells[1][0], kLowest));
  EXPECT_TRUE(near(png.cells[0][1], kHighest));
}

TEST(Picture, PngDefaultSizeAndSvgPdfOfTheStatedSize) {
  json doc = document(kAxis3, kAxis3, kValues3);
  doc["singular_segments"] = {{0.5, 0, 0.5, 2}, {0, 1.5, 2, 1.5}};
  const std::string dir = fresh_dir();
  HelperResult r = run_helper({"--output=" + dir + "/m.png", "--format=png"}, doc.dump());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // PNG: signature, then IHDR with width and height as 4-byte big-endian integers.
  const std::string png = slurp(dir + "/m.png");
  ASSERT_GE(png.size(), 24u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(png.substr(12, 4), "IHDR");
  const auto be32 = [&](size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) |
           (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  EXPECT_EQ(be32(16), 800);
  EXPECT_EQ(be32(20), 600);

  r = run_helper({"--output=" + dir + "/m.svg", "--format=svg", "--size=640x480"}, doc.dump());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string svg = slurp(dir + "/m.svg");
  const size_t root = svg.find("<svg");
  ASSERT_NE(root, std::string::npos);
  const std::string tag = svg.substr(root, svg.find('>', root) - root);
  EXPECT_NE(tag.find("width=\"640pt\""), std::string::npos) << tag;
  EXPECT_NE(tag.find("height=\"480pt\""), std::string::npos) << tag;

  r = run_helper({"--output=" + dir + "/m.pdf", "--format=pdf", "--size=400x300", "--log"},
                 doc.dump());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string pdf = slurp(dir + "/m.pdf");
  EXPECT_EQ(pdf.substr(0, 5), "%PDF-");
  EXPECT_NE(pdf.find("%%EOF", pdf.size() > 16 ? pdf.size() - 16 : 0), std::string::npos);
  EXPECT_NE(pdf.find("/MediaBox [ 0 0 400 300 ]"), std::string::npos);
  for (const std::string& f : entries(dir)) std::remove((dir + "/" + f).c_str());
  rmdir(dir.c_str());
}

TEST(Picture, SingularSegmentsAreWhiteLinesOnTop) {
  // In the SVG (cairo writes each stroke as a path with its colour), the singular set is the one
  // white stroke, and a map without segments has none.
  const auto white_strokes = [](const json& doc) {
    const std::string dir = fresh_dir();
    const HelperResult r = run_helper({"--output=" + dir + "/m.svg", "--format=svg"}, doc.dump());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const std::string svg = slurp(dir + "/m.svg");
    std::remove((dir + "/m.svg").c_str());
    rmdir(dir.c_str());
    size_t count = 0;
    for (size_t at = 0; (at = svg.find("stroke:rgb(100%,100%,100%)", at)) != std::string::npos;
         ++at)
      ++count;
    return count;
  };
  json doc = document(kAxis3, kAxis3, kValues3);
  EXPECT_EQ(white_strokes(doc), 0u);
  doc["singular_segments"] = {{0.5, 0, 0.5, 2}, {0, 1.5, 2, 1.5}};
  EXPECT_GE(white_strokes(doc), 2u);  // the legend's sample and the segments' path
  // In the PNG: the plot spans [0, 2] x [0, 2] (half cells at the borders), and png_cells.py
  // probes the centres of its thirds. A segment along y = 5/3 (the top third's centre) from
  // x = 0 to 0.6 is white on top of the heat map at the top left probe and nowhere near the
  // others. (It crosses neither the middle row nor the middle column, where png_cells.py finds
  // the plot.)
  doc["singular_segments"] = {{0, 5.0 / 3, 0.6, 5.0 / 3}};
  const Png png = draw_png(doc, {}, 3);
  ASSERT_EQ(png.white.size(), 3u);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(png.white[r][c], r == 0 && c == 0) << "row " << r << ", column " << c;
  doc["singular_segments"] = json::array();
  EXPECT_FALSE(draw_png(doc, {}, 3).white[0][0]) << "white without a segment";
}

// One line "moro-cli-map: error: ..." containing `mention`, exit `code`, and an empty directory.
void expect_refused(const std::vector<std::string>& args, const std::string& input, int code,
                    const std::string& mention, const std::string& dir) {
  const HelperResult r = run_helper(args, input);
  EXPECT_EQ(r.exit_code, code) << input.substr(0, 200) << "\n" << r.err;
  EXPECT_EQ(r.err.rfind("moro-cli-map: error: ", 0), 0u) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_NE(r.err.find(mention), std::string::npos) << r.err;
  EXPECT_TRUE(entries(dir).empty()) << "left behind: " << entries(dir).front();
}

TEST(Picture, MalformedDocumentsAreRefusedWithoutAFile) {
  const std::string dir = fresh_dir();
  const std::vector<std::string> args{"--output=" + dir + "/m.png", "--format=png"};
  const json good = document(kAxis3, kAxis3, kValues3);
  const auto with = [&](const char* key, const json& v) {
    json d = good;
    d[key] = v;
    return d.dump();
  };
  json missing = good;
  missing.erase("values");
  expect_refused(args, "{\"robot\": ", 1, "not valid JSON", dir);
  expect_refused(args, "[1, 2]", 1, "expected one JSON object", dir);
  expect_refused(args, missing.dump(), 1, "'values'", dir);
  expect_refused(args, with("values", {{0, 1, 2}, {3, 4, 5}}), 1, "3 rows", dir);
  expect_refused(args, with("values", {{0, 1, 2}, {3, 4}, {6, 7, 8}}), 1, "'values'[1]", dir);
  expect_refused(args, with("values", {{0, 1, 2}, {3, "4", 5}, {6, 7, 8}}), 1, "'values'[1][1]",
                 dir);
  expect_refused(args, with("x", {0, "1", 2}), 1, "'x'[1]", dir);
  expect_refused(args, with("x", {0, 2, 1}), 1, "ascending or descending", dir);
  expect_refused(args, with("y", json::array()), 1, "'y'", dir);
  expect_refused(args, with("q", {0, 0}), 1, "'q'", dir);
  expect_refused(args, with("units", {"rad", "furlong"}), 1, "'units'", dir);
  expect_refused(args, with("singular_segments", {{0, 1, 2}}), 1, "'singular_segments'[0]", dir);
  expect_refused(args, with("shard", "2/4"), 1, "merge", dir);
  // Every cut of a valid document is refused the same way: no crash, no file.
  const std::string text = good.dump();
  for (size_t cut = 0; cut < text.size(); cut += 7)
    expect_refused(args, text.substr(0, cut), 1, "", dir);
  rmdir(dir.c_str());
}

TEST(Picture, BadArgumentsAndUnwritablePathsAreRefused) {
  const std::string dir = fresh_dir();
  const std::string doc = document(kAxis3, kAxis3, kValues3).dump();
  const std::string out = "--output=" + dir + "/m.png";
  expect_refused({out, "--format=gif"}, doc, 2, "--format", dir);
  expect_refused({out, "--format=png", "--size=99x600"}, doc, 2, "--size", dir);
  expect_refused({out, "--format=png", "--size=800by600"}, doc, 2, "--size", dir);
  expect_refused({"--format=png"}, doc, 2, "--output", dir);
  expect_refused({out, "--format=png", "--log"},
                 document({0, 1}, {0, 1}, {{1, 2}, {2, 2}}, "rank").dump(), 2, "--log", dir);
  expect_refused({"--output=" + dir + "/no/such/dir/m.png", "--format=png"}, doc, 3,
                 "cannot write " + dir + "/no/such/dir/m.png", dir);
  // A directory in the way of the file: the temporary is removed again.
  mkdir((dir + "/m.pdf").c_str(), 0755);
  const HelperResult r = run_helper({"--output=" + dir + "/m.pdf", "--format=pdf"}, doc);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("cannot write"), std::string::npos) << r.err;
  EXPECT_EQ(entries(dir), std::vector<std::string>{"m.pdf"});
  rmdir((dir + "/m.pdf").c_str());
  rmdir(dir.c_str());
}

TEST(Picture, MoroCliDoesNotLinkCairo) {
  FILE* p = popen(("ldd " + quoted(moro::test::cli_path())).c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string text;
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) text.append(buf, n);
  EXPECT_EQ(pclose(p), 0);
  if (text.find("statically linked") != std::string::npos) {
    // The release binary (MORO_STATIC_CLI): cairo linked in would bring its symbols along.
    std::ifstream in(moro::test::cli_path(), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_GT(bytes.size(), 100000u);
    EXPECT_NE(bytes.find("moro-cli-map"), std::string::npos);  // the helper it runs instead
    EXPECT_EQ(bytes.find("cairo_"), std::string::npos);
    return;
  }
  EXPECT_NE(text.find("libc.so"), std::string::npos) << text;  // ldd did list the libraries
  EXPECT_EQ(text.find("cairo"), std::string::npos) << text;
}

}  // namespace

}  // namespace unity_test_picture
