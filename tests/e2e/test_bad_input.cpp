// Every malformed input a new user is likely to try: the contract's exit code, exactly one
// "moro-cli: error:" line naming what and where, and nothing (or only complete records) on stdout.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <utility>
#include <vector>

#include "run_cli.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_bad_input {

namespace {
using moro::test::error_problems;
using moro::test::run_cli;
using moro::test::temp_file;

const std::string k2R = moro::test::robot("planar_2r.yaml");

struct Case {
  std::vector<std::string> args;
  std::string input;
  int code;
  std::vector<std::string> mentions;
};

void expect_errors(const std::vector<Case>& cases) {
  for (const Case& c : cases) {
    std::string cmd;
    for (const auto& a : c.args) cmd += a + " ";
    SCOPED_TRACE("moro-cli " + cmd +
                 (c.input.empty() ? "" : "<<< '" + c.input.substr(0, 60) + "'"));
    const auto r = run_cli(c.args, c.input, 10);
    EXPECT_EQ(error_problems(r, c.code, c.mentions), "");
  }
}

std::string nested(int depth) {
  return "joints: " + std::string(depth, '[') + std::string(depth, ']') + "\n";
}
}  // namespace

TEST(BadInput, RobotFilesAreExit3NamingFileLineAndColumn) {
  const std::string dup =
      temp_file("joints:\n  - {type: revolute, a: 1}\n  - {type: revolute, a: 1, a: 2}\n");
  const std::string syntax =
      temp_file("joints:\n  - {type: revolute, a: 1\n  - {type: revolute, a: 1}\n");
  const std::string typo = temp_file("joints:\n  - type: revolute\n    lenght: 1\n");
  const std::string top_typo = temp_file("jionts:\n  - type: revolute\n");
  const std::string text = temp_file("joints:\n  - type: revolute\n    a: one\n");
  const std::string list = temp_file("joints:\n  - type: revolute\n    d: [1, 2]\n");
  const std::string type = temp_file("joints:\n  - type: spherical\n");
  const std::string no_joints = temp_file("name: arm\n");
  const std::string empty = temp_file("");
  const std::string nul = temp_file(std::string("joints:\n  - {type: r}\n\0\x01\x02\xff", 25));
  const std::string high = temp_file("\xff\xfe\x80\x81 garbage \x9f\n\xc3\x28\n");
  const std::string deep = temp_file(nested(5000));
  const std::string deep_map =
      temp_file("joints:\n  - " + std::string(3000, '{') + "a: 1" + std::string(3000, '}') + "\n");
  expect_errors({
      {{"fk", "/nonexistent/arm.yaml", "--q=0"}, "", 3, {"/nonexistent/arm.yaml", "no such file"}},
      {{"fk", "/tmp", "--q=0"}, "", 3, {"/tmp", "directory"}},
      {{"jacobian", dup, "--q=0,0"}, "", 3, {dup + ":3:", "duplicate key 'a'"}},
      {{"jacobian", syntax, "--q=0,0"}, "", 3, {syntax + ":3:", "invalid YAML"}},
      {{"jacobian", typo, "--q=0"}, "", 3, {typo + ":3:5", "'lenght'"}},
      {{"jacobian", top_typo, "--q=0"},
       "",
       3,
       {top_typo + ":1:1", "'jionts'", "did you mean 'joints'"}},
      {{"jacobian", text, "--q=0"}, "", 3, {text + ":3:8", "'one'"}},
      {{"jacobian", list, "--q=0"}, "", 3, {list + ":3:8", "d:"}},
      {{"jacobian", type, "--q=0"}, "", 3, {type + ":2:11", "'spherical'"}},
      {{"jacobian", no_joints, "--q=0"}, "", 3, {no_joints + ":1:1", "joints"}},
      {{"jacobian", empty, "--q=0"}, "", 3, {empty, "empty"}},
      {{"fk", nul, "--q=0"}, "", 3, {nul + ":3", "binary"}},
      {{"fk", high, "--q=0"}, "", 3, {high + ":"}},
      {{"fk", deep, "--q=0"}, "", 3, {deep + ":", "nested"}},
      {{"fk", deep_map, "--q=0"}, "", 3, {deep_map + ":2:"}},
      // The file is checked before stdin is read.
      {{"jacobian", typo}, "0\n", 3, {typo + ":3:5"}},
  });
}

TEST(BadInput, OptionsAreExit2NamingTheOption) {
  const std::string no_com = k2R;
  expect_errors({
      {{"point-jacobian", k2R, "--q=0,0", "--link=0", "--point=1,0,0"},
       "",
       2,
       {"--link", "1..2", "got 0"}},
      {{"point-jacobian", k2R, "--q=0,0", "--link=3", "--point=1,0,0"},
       "",
       2,
       {"--link", "1..2", "got 3"}},
      {{"point-jacobian", k2R, "--q=0,0", "--link=x", "--point=1,0,0"}, "", 2, {"--link", "'x'"}},
      {{"point-jacobian", k2R, "--q=0,0", "--com=1"}, "", 2, {"--com", "com", "link 1"}},
      {{"point-jacobian", k2R, "--q=0,0", "--com=0"}, "", 2, {"--com", "1..2", "got 0"}},
      {{"point-jacobian", k2R, "--q=0,0", "--link=1", "--point=1,0"},
       "",
       2,
       {"--point", "3 coordinates", "got 2"}},
      {{"point-jacobian", k2R, "--q=0,0", "--link=1", "--point=a,0,0"}, "", 2, {"--point", "'a'"}},
      {{"point-jacobian", k2R, "--q=0,0", "--link=1"}, "", 2, {"--link", "--point"}},
      {{"point-jacobian", k2R, "--q=0,0"}, "", 2, {"--link", "--com"}},
      {{"point-jacobian", k2R, "--q=0,0", "--link=1", "--point=0,0,0", "--com=1"},
       "",
       2,
       {"--com"}},
      {{"jacobian", k2R, "--q=0,0", "--bogus"}, "", 2, {"--bogus"}},
      {{"jacobian", k2R, "--q=0,0", "extra"}, "", 2, {"extra"}},
      {{"jacobian", "--q=0,0"}, "", 2, {"ROBOT"}},
      {{"jacobain", k2R, "--q=0,0"}, "", 2, {"unknown subcommand 'jacobain'", "jacobian"}},
      {{}, "", 2, {"subcommand", "fk", "jacobian", "point-jacobian"}},
      {{"--bogus"}, "", 2, {"--bogus", "subcommand"}},
      {{"jacobian", k2R, "--q=0,0", "--format=xml"}, "", 2, {"--format", "'xml'"}},
      {{"jacobian", k2R, "--q=0,0", "--precision=0"}, "", 2, {"--precision", "'0'"}},
      {{"jacobian", k2R, "--q=0,0", "--precision=99"}, "", 2, {"--precision", "'99'"}},
      {{"jacobian", k2R, "--q=0,0", "--precision=abc"}, "", 2, {"--precision", "'abc'"}},
      {{"jacobian", k2R, "--q="}, "", 2, {"--q"}},
      {{"jacobian", k2R, "--q"}, "", 2, {"--q"}},
      {{"jacobian", k2R, "--q=0,0", "--q=1,1"}, "", 2, {"--q"}},
      {{"jacobian", k2R, "--q", "--format=json"}, "", 2, {"--q", "--format=json"}},
      // Option errors name the subcommand; misspellings get the nearest option.
      {{"jacobian", k2R, "--q=0,0", "--fromat=json"}, "", 2, {"error: jacobian: ", "--format?"}},
      {{"rank", k2R, "--q=0,0", "--lost-direction"}, "", 2, {"did you mean --lost-directions?"}},
      {{"fk", k2R, "--q=0,0", "-x"}, "", 2, {"error: fk: ", "'-x'"}},
      {{"fk", k2R, "--q=0,0", "-f", "xml"}, "", 2, {"--format", "'xml'"}},
      // Flags take no value.
      {{"fk", k2R, "--q=0,0", "--deg=false"}, "", 2, {"--deg is a flag", "'--deg=false'"}},
      {{"fk", k2R, "--q=0,0", "--deg="}, "", 2, {"--deg is a flag"}},
      {{"rank", k2R, "--q=0,0", "--strict-limits=no"}, "", 2, {"--strict-limits is a flag"}},
      {{"singularities", k2R, "--q=0,0", "--fail-if-singular=0"}, "", 2, {"--fail-if-singular"}},
      // Magnitudes that would overflow, with the option and the position.
      {{"point-jacobian", k2R, "--q=0,0", "--link=1", "--point=1e101,0,0"},
       "",
       2,
       {"--point", "1e+101", "position 1"}},
      {{"velocity", k2R, "--q=0,0", "--qd=0,-1e300"}, "", 2, {"--qd", "-1e+300", "position 2"}},
      {{"velocity-ik", k2R, "--q=0,1", "--v=0,0,0,0,0,1e200"}, "", 2, {"--v", "position 6"}},
      {{"nullspace", k2R, "--q=0,1", "--project=1e200,0"}, "", 2, {"--project", "position 1"}},
      {{"velocity-ik", k2R, "--q=0,1", "--v=0,0,0,0,0,1", "--qd-limits=1e200"},
       "",
       2,
       {"--qd-limits", "1e+200"}},
  });
}

TEST(BadInput, ConfigurationsInQAreExit4) {
  expect_errors({
      {{"jacobian", k2R, "--q=1"}, "", 4, {"--q", "expected 2 joint values", "got 1"}},
      {{"jacobian", k2R, "--q=1,2,3"}, "", 4, {"--q", "expected 2 joint values", "got 3"}},
      {{"jacobian", k2R, "--q=nan,0"}, "", 4, {"--q", "finite", "nan"}},
      {{"jacobian", k2R, "--q=0,inf"}, "", 4, {"--q", "finite", "inf"}},
      {{"jacobian", k2R, "--q=0,-inf"}, "", 4, {"--q", "finite"}},
      {{"jacobian", k2R, "--q=1e999,0"}, "", 4, {"--q", "finite", "1e999"}},
      {{"jacobian", k2R, "--q=1/0,0"}, "", 4, {"--q", "finite"}},
      {{"jacobian", k2R, "--q=abc,0"}, "", 4, {"--q", "'abc'"}},
      {{"jacobian", k2R, "--q=1,,2"}, "", 4, {"--q", "empty"}},
      {{"fk", k2R, "--q=0,0,"}, "", 4, {"--q", "empty"}},
      {{"point-jacobian", k2R, "--q=0", "--link=1", "--point=0,0,0"}, "", 4, {"--q", "got 1"}},
  });
}

TEST(BadInput, ConfigurationsOnStdinAreExit4NamingTheLine) {
  expect_errors({
      {{"jacobian", k2R}, "1 2 3\n", 4, {"stdin:1:", "expected 2 joint values", "got 3"}},
      {{"jacobian", k2R}, "[1]\n", 4, {"stdin:1:", "got 1"}},
      {{"jacobian", k2R}, "{\"q\": [1, 2, 3]}\n", 4, {"stdin:1:", "got 3"}},
      {{"jacobian", k2R}, "nan 0\n", 4, {"stdin:1:", "NaN"}},
      {{"jacobian", k2R}, "0 inf\n", 4, {"stdin:1:", "infinity", "q2"}},
      {{"jacobian", k2R}, "1e999 0\n", 4, {"stdin:1:", "finite", "1e999"}},
      {{"jacobian", k2R}, "[1e999, 0]\n", 4, {"stdin:1:", "1e999"}},
      {{"jacobian", k2R}, "{\"q\": [1e999, 0]}\n", 4, {"stdin:1:", "1e999"}},
      {{"jacobian", k2R}, "{\"q\": [NaN, 0]}\n", 4, {"stdin:1:", "JSON"}},
      {{"jacobian", k2R}, "{\"q\": [\"1\", 0]}\n", 4, {"stdin:1:", "\"1\""}},
      {{"jacobian", k2R}, "{\"x\": [1, 0]}\n", 4, {"stdin:1:", "\"q\""}},
      {{"jacobian", k2R}, "{\"q\": [1, 0], \"q\": [2, 0]}\n", 4, {"stdin:1:", "one \"q\""}},
      {{"jacobian", k2R}, "[1, 0\n", 4, {"stdin:1:", "]"}},
      {{"jacobian", k2R}, "[1 0]\n", 4, {"stdin:1:", "','"}},
      {{"jacobian", k2R}, "1,,0\n", 4, {"stdin:1:", "empty"}},
      {{"jacobian", k2R}, "1,0,\n", 4, {"stdin:1:", "','"}},
      {{"jacobian", k2R}, "hello world\n", 4, {"stdin:1:", "'hello'"}},
      {{"jacobian", k2R}, "0x10 0\n", 4, {"stdin:1:", "'0x10'"}},
      {{"jacobian", k2R}, "1.5e 0\n", 4, {"stdin:1:", "'1.5e'"}},
      {{"jacobian", k2R}, "\n\n  \n1 2 3\n", 4, {"stdin:4:"}},
      {{"jacobian", k2R}, std::string("\x01\x02\x1b[31m 0\n"), 4, {"stdin:1:"}},
      {{"jacobian", k2R}, std::string("0 0\0\n", 5), 4, {"stdin:1:"}},
      {{"jacobian", k2R}, "# header\n\n1 2 3\n", 4, {"stdin:3:", "got 3"}},
      {{"jacobian", k2R}, "#\n0 0 # trailing\n", 4, {"stdin:2:", "'#'"}},
      {{"velocity", k2R, "--qd=0,0"}, "{\"q\": [0, 0], \"qd\": [1e999, 0]}\n", 4, {"stdin:1:"}},
      {{"velocity", k2R, "--qd=0,0"}, "{\"q\": [0, 0], \"qd\": \"fast\"}\n", 4, {"\"qd\""}},
      {{"velocity", k2R, "--qd=0,0"}, "{\"q\": [0, 0], \"qd\": [1], \"qd\": [2]}\n", 4, {"one"}},
      {{"velocity", k2R}, "0 0\n", 4, {"stdin:1:", "\"qd\"", "--qd"}},
      {{"velocity-ik", k2R, "--task=vx,vy"}, "{\"q\": [0, 1], \"v\": [1, 2, 3]}\n", 4, {"got 3"}},
      {{"fk", moro::test::robot("puma560.yaml"), "--strict-limits"},
       "0 -1 0 0 0 0\n",
       4,
       {"stdin:1:", "q2 = -1", "outside its limits"}},
  });
}

TEST(BadInput, HugeLinesAreRefusedWithoutWaitingForTheirEnd) {
  const std::string huge(3 << 20, '1');  // one 3 MiB "number", no newline
  expect_errors({
      {{"jacobian", k2R}, huge, 4, {"stdin:1:", "line longer than"}},
      {{"jacobian", k2R}, "\n" + huge + "\n", 4, {"stdin:2:"}},
  });
  // A long but sane line (many blanks) is still one configuration.
  const auto r =
      run_cli({"jacobian", k2R, "--format=json"}, "0" + std::string(100000, ' ') + "0\n", 10);
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(BadInput, ABadStdinLineKeepsTheCompleteRecordsBeforeIt) {
  // Each subcommand once, in both formats between them (each run is a process start).
  const std::vector<std::pair<std::string, std::string>> runs = {{"fk", "table"},
                                                                 {"jacobian", "json"},
                                                                 {"point-jacobian", "table"},
                                                                 {"point-jacobian", "json"}};
  for (const auto& [cmd, format] : runs) {
    std::vector<std::string> args = {cmd, k2R, "--format=" + format};
    if (cmd == "point-jacobian") args.insert(args.end(), {"--link=1", "--point=0.5,0,0"});
    const std::string good = "0.1 0.2\n\n[0.3, 0.4]\n";
    const auto before = run_cli(args, good);
    ASSERT_EQ(before.exit_code, 0) << before.err;
    ASSERT_FALSE(before.out.empty());
    SCOPED_TRACE(cmd + " --format=" + format);
    EXPECT_EQ(error_problems(run_cli(args, good + "0.5 oops\n0.7 0.8\n"), 4, {"stdin:4:", "'oops'"},
                             before.out),
              "");
  }
  // Past the output buffer (64 KiB): what was already written ends with a complete record too.
  std::string many;
  for (int i = 0; i < 3000; ++i) many += std::to_string(i * 1e-3) + " 0.5\n";
  const auto before = run_cli({"jacobian", k2R, "--format=json"}, many);
  ASSERT_GT(before.out.size(), 1u << 17);
  EXPECT_EQ(error_problems(run_cli({"jacobian", k2R, "--format=json"}, many + "1 2 3\n"), 4,
                           {"stdin:3001:"}, before.out),
            "");
}

// Seeded streams of hostile and valid lines: the run ends at the first bad line with exit 4 and
// one error line naming it, after exactly the records of the valid lines before it (comments and
// blank lines count as lines but give no record); or exits 0 with every record.
TEST(BadInput, SeededHostileStreamsStopAtTheFirstBadLine) {
  struct Line {
    std::string text;
    int kind;  // 0 skipped, 1 a record, 2 bad
  };
  const std::vector<Line> pool = {
      {"# q1 .. q6", 0},
      {"", 0},
      {"   # indented comment", 0},
      {"0 0 0 0 0 0", 1},
      {"0.1,0.2,0.3,0.4,0.5,0.6", 1},
      {"{\"q\": [0, 0, 0, 0, 0, 0], \"qd\": [1, 0, 0, 0, 0, 0]}", 1},
      {"[0, 1, 0, 0, 0, 0]", 1},
      {"0 4 0 0 0 0", 2},  // q2 beyond 225 deg (--strict-limits)
      {"{\"q\": [0, 0, 0, 0, 0, 0], \"qd\": [1]}", 2},
      {"{\"q\": [0, 0, 0, 0, 0, 0], \"qd\": [0, 0, 0, 0, 0, 1e200]}", 2},
      {"0 0 0 0 0 1e200", 2},
      {"1 2", 2},
      {"pi/2 0 0 0 0 0", 2},
      {"{\"q\": [0, 0, 0, 0, 0, 0], \"qd\": [1, 0, 0, 0, 0, 0], \"qd\": [0]}", 2},
  };
  std::mt19937 rng(20261215);
  const std::string puma = moro::test::robot("puma560.yaml");
  for (int it = 0; it < 30; ++it) {
    std::string input;
    long records = 0, bad_line = 0;
    const int count = std::uniform_int_distribution<int>(1, 8)(rng);
    for (int i = 1; i <= count; ++i) {
      const Line& l = pool[std::uniform_int_distribution<size_t>(0, pool.size() - 1)(rng)];
      input += l.text + "\n";
      if (bad_line) continue;
      if (l.kind == 1) ++records;
      if (l.kind == 2) bad_line = i;
    }
    SCOPED_TRACE(input);
    const auto r =
        run_cli({"velocity", puma, "--qd=0,1,0,0,0,0", "--format=json", "--strict-limits"}, input);
    EXPECT_EQ(static_cast<long>(moro::test::lines(r.out).size()), records);
    if (bad_line) {
      EXPECT_EQ(r.exit_code, 4);
      EXPECT_EQ(r.err.rfind("moro-cli: error: stdin:" + std::to_string(bad_line) + ": ", 0), 0u)
          << r.err;
      EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
    } else {
      EXPECT_EQ(r.exit_code, 0) << r.err;
      EXPECT_EQ(r.err, records ? "" : "moro-cli: note: no configurations read\n");
    }
  }
}

}  // namespace unity_test_bad_input
