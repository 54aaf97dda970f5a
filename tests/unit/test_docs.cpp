// The documentation's examples must stay true: every ```yaml block in docs/ loads.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "moro/robot_file.hpp"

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
