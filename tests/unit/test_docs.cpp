// The documentation's examples must stay true: every ```yaml block in docs/ loads. And the
// repository stands alone: no file refers to anything outside it, every relative Markdown link
// resolves.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "markdown_anchor.hpp"
#include "moro/robot_file.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_docs {

namespace {
std::vector<std::string> yaml_blocks(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  std::vector<std::string> blocks;
  size_t pos = 0;
  while ((pos = text.find("```yaml\n", pos)) != std::string::npos) {
    const size_t start = pos + 8;
    const size_t end = text.find("```", start);
    if (end == std::string::npos) break;
    blocks.push_back(text.substr(start, end - start));
    pos = end + 3;
  }
  return blocks;
}
}  // namespace

TEST(Docs, EveryYamlExampleLoads) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(MORO_SOURCE_DIR "/docs")) {
    if (entry.path().extension() != ".md") continue;
    for (const auto& block : yaml_blocks(entry.path().string())) {
      ++count;
      EXPECT_NO_THROW(moro::parse_robot(block, entry.path().filename().string())) << block;
    }
  }
  EXPECT_GE(count, 1);
}

TEST(Docs, RobotFileExampleIsThePuma560) {
  const auto blocks = yaml_blocks(MORO_SOURCE_DIR "/docs/robot-file.md");
  ASSERT_FALSE(blocks.empty());
  const moro::Robot robot = moro::parse_robot(blocks.front(), "robot-file.md");
  EXPECT_EQ(robot.dof(), 6);
  EXPECT_EQ(robot.name(), "puma560");
  EXPECT_NEAR(robot.joint(2).a, 0.4318, 0);
  EXPECT_NEAR(robot.joint(3).alpha, -M_PI / 2, 0);
  EXPECT_NEAR(robot.base().translation().z(), 0.6718, 0);
  EXPECT_NEAR(robot.tool().translation().z(), 0.1, 0);
  ASSERT_TRUE(robot.joint(2).limits.has_value());
  EXPECT_NEAR(robot.joint(2).limits->hi, 3.93, 0);
}

namespace {
namespace fs = std::filesystem;

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) lines.push_back(l);
  return lines;
}

std::string rel(const fs::path& p) {
  return fs::relative(p, MORO_SOURCE_DIR).generic_string();
}

// The text files users get with the repository (binary files, with a NUL byte, are skipped).
std::vector<fs::path> repository_text_files() {
  std::vector<fs::path> files;
  const fs::path root(MORO_SOURCE_DIR);
  for (const char* top : {"docs", "README.md", "src", "include", "tests", "scripts", "robots"}) {
    const fs::path p = root / top;
    if (fs::is_regular_file(p)) files.push_back(p);
    if (!fs::is_directory(p)) continue;
    for (const auto& e : fs::recursive_directory_iterator(p))
      if (e.is_regular_file() && read_all(e.path()).find('\0') == std::string::npos)
        files.push_back(e.path());
  }
  return files;
}

std::vector<fs::path> markdown_files() {
  std::vector<fs::path> files{fs::path(MORO_SOURCE_DIR) / "README.md"};
  for (const auto& e : fs::directory_iterator(fs::path(MORO_SOURCE_DIR) / "docs"))
    if (e.path().extension() == ".md") files.push_back(e.path());
  return files;
}

// Markdown lines outside ``` fences, with their 1-based numbers.
std::vector<std::pair<int, std::string>> prose_lines(const fs::path& md) {
  std::vector<std::pair<int, std::string>> out;
  bool fenced = false;
  int number = 0;
  for (const std::string& l : lines_of(read_all(md))) {
    ++number;
    if (l.rfind("```", 0) == 0) {
      fenced = !fenced;
      continue;
    }
    if (!fenced) out.emplace_back(number, l);
  }
  return out;
}

std::set<std::string> anchors_of(const fs::path& md) {
  std::set<std::string> anchors;
  for (const auto& [number, l] : prose_lines(md))
    if (l.rfind('#', 0) == 0)
      anchors.insert(moro::test::anchor(l.substr(l.find_first_not_of('#') + 1)));
  return anchors;
}
}  // namespace

TEST(Docs, NoReferenceOutsideTheRepository) {
  // Built from pieces so that this file does not match itself.
  const std::vector<std::string> outside = {std::string("shared") + "/", std::string("/wo") + "rk/",
                                            std::string("/ho") + "me/", std::string("/ro") + "ot/"};
  const std::vector<fs::path> files = repository_text_files();
  EXPECT_GE(files.size(), 50u);
  for (const fs::path& f : files) {
    int number = 0;
    for (const std::string& l : lines_of(read_all(f))) {
      ++number;
      for (const std::string& pattern : outside)
        EXPECT_EQ(l.find(pattern), std::string::npos)
            << rel(f) << ":" << number << ": refers to '" << pattern
            << "', outside the repository (users only get the repository; see docs/theory.md)\n  "
            << l;
    }
  }
}

TEST(Docs, RelativeMarkdownLinksResolve) {
  static const std::regex link(R"(\]\(([^)\s]*)\))");
  int checked = 0;
  for (const fs::path& md : markdown_files()) {
    for (const auto& [number, l] : prose_lines(md)) {
      for (std::sregex_iterator it(l.begin(), l.end(), link), end; it != end; ++it) {
        const std::string target = (*it)[1].str();
        if (target.rfind("http://", 0) == 0 || target.rfind("https://", 0) == 0 ||
            target.rfind("mailto:", 0) == 0)
          continue;
        const std::string where =
            rel(md) + ":" + std::to_string(number) + ": link '" + target + "'";
        EXPECT_FALSE(!target.empty() && target[0] == '/') << where << " is an absolute path";
        const size_t hash = target.find('#');
        const std::string file = target.substr(0, hash);
        const fs::path resolved = file.empty() ? md : md.parent_path() / file;
        ++checked;
        if (!fs::exists(resolved)) {
          ADD_FAILURE() << where << ": " << rel(resolved.lexically_normal()) << " does not exist";
          continue;
        }
        if (hash == std::string::npos || resolved.extension() != ".md") continue;
        EXPECT_TRUE(anchors_of(resolved).count(target.substr(hash + 1)))
            << where << ": no such heading in " << rel(resolved.lexically_normal());
      }
    }
  }
  EXPECT_GE(checked, 30);
}

TEST(Docs, NamedMarkdownFilesExist) {
  // A document named in the text (`theory.md`, docs/cli.md, ...) is one of the repository's.
  static const std::regex name(R"([A-Za-z0-9_./-]*[A-Za-z0-9_-]\.md\b)");
  const fs::path root(MORO_SOURCE_DIR);
  for (const fs::path& md : markdown_files()) {
    for (const auto& [number, l] : prose_lines(md)) {
      for (std::sregex_iterator it(l.begin(), l.end(), name), end; it != end; ++it) {
        const std::string n = (*it).str();
        if (it->position() > 0 && l[it->position() - 1] == ':') continue;  // a URL
        EXPECT_NE(n[0], '/') << rel(md) << ":" << number << ": names " << n << ", an absolute path";
        const bool found = fs::exists(md.parent_path() / n) || fs::exists(root / n) ||
                           fs::exists(root / "docs" / n);
        EXPECT_TRUE(found) << rel(md) << ":" << number << ": names " << n
                           << ", which is not in the repository";
      }
    }
  }
}

}  // namespace unity_test_docs
