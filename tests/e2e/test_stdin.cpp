// Configurations on standard input: the three line formats, blank lines, input order, line
// endings, empty input, and a terminal on stdin (the tool explains instead of waiting).
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "run_cli.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_stdin {

namespace {
using moro::test::error_problems;
using moro::test::lines;
using moro::test::run_cli;
using nlohmann::json;

const std::string k2R = moro::test::robot("planar_2r.yaml");

// Planar 2R (a1 = a2 = 1) tool position.
std::vector<double> p_2R(double q1, double q2) {
  return {std::cos(q1) + std::cos(q1 + q2), std::sin(q1) + std::sin(q1 + q2), 0};
}

std::vector<json> records(const std::string& out) {
  std::vector<json> v;
  for (const auto& l : lines(out)) v.push_back(json::parse(l));
  return v;
}
}  // namespace

TEST(Stdin, AllThreeFormatsBlankLinesAndInputOrder) {
  const std::string input =
      "[0.1, 0.2]\n"
      "\n"
      "   \t \n"
      "{\"q\": [0.3, -0.4]}\n"
      "0.5 0.6\n"
      "0.7,0.8\n"
      "  0.9 ,\t-1.0  \n"
      "{\"q\":[1.1,1.2], \"label\": \"extra keys are ignored\"}\n"
      "[ -1.3 ,1.4 ]\n"
      "1.5\t1.6\n"
      "+1.7 -1.8e0\n";
  const std::vector<std::vector<double>> want = {{0.1, 0.2},  {0.3, -0.4}, {0.5, 0.6},
                                                 {0.7, 0.8},  {0.9, -1},   {1.1, 1.2},
                                                 {-1.3, 1.4}, {1.5, 1.6},  {1.7, -1.8}};
  const auto r = run_cli({"fk", k2R, "--format=json"}, input);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const auto recs = records(r.out);
  ASSERT_EQ(recs.size(), want.size()) << r.out;
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(recs[i].at("q").get<std::vector<double>>(), want[i]) << "record " << i;
    const auto p = p_2R(want[i][0], want[i][1]);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(recs[i].at("position")[k].get<double>(), p[k], 1e-12);
  }
}

TEST(Stdin, CrLfLineEndingsAndNoFinalNewline) {
  const auto r = run_cli({"jacobian", k2R, "--format=json"}, "0.1 0.2\r\n\r\n[0.3,0.4]\r\n0.5,0.6");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto recs = records(r.out);
  ASSERT_EQ(recs.size(), 3u) << r.out;
  EXPECT_EQ(recs[2].at("q").get<std::vector<double>>(), (std::vector<double>{0.5, 0.6}));
  EXPECT_EQ(r.out.back(), '\n');
}

TEST(Stdin, TinyNumbersUnderflowLikeInQ) {
  const auto r = run_cli({"jacobian", k2R, "--format=json"}, "1e-400 0\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out).at("q")[0].get<double>(), 0.0);
}

TEST(Stdin, ManyConfigurationsStayInOrder) {
  std::string input;
  const int count = 5000;
  for (int i = 0; i < count; ++i)
    input += std::to_string(i) + "e-4 " + std::to_string(-i) + "e-4\n";
  const auto r = run_cli({"jacobian", k2R, "--format=json"}, input);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto ls = lines(r.out);
  ASSERT_EQ(ls.size(), static_cast<size_t>(count));
  for (int i = 0; i < count; i += 499) {
    const json j = json::parse(ls[static_cast<size_t>(i)]);
    EXPECT_NEAR(j.at("q")[0].get<double>(), i * 1e-4, 1e-15) << "record " << i;
    // J(1,0) = cos q1 + cos(q1 + q2) = cos q1 + 1 here.
    EXPECT_NEAR(j.at("J")[1][0].get<double>(), std::cos(i * 1e-4) + 1, 1e-12);
  }
}

TEST(Stdin, TableRecordsNameTheirLine) {
  const auto r = run_cli({"jacobian", k2R}, "0 0\n\n0.1 0.2\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("[stdin line 1]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[stdin line 3]"), std::string::npos) << r.out;
}

// No configuration at all (empty input, or only blank and comment lines) is an empty stream of
// results: exit 0 and no output, as `grep`/`jq` do for empty input, so pipelines over possibly
// empty files need no special case; a note on stderr says that nothing was read.
TEST(Stdin, EmptyInputIsAnEmptyResult) {
  for (const char* input : {"", "\n\n  \n\t\n", "# q1 q2\n  # nothing\n"}) {
    for (const std::string format : {"json", "table"}) {
      const auto r = run_cli({"jacobian", k2R, "--format=" + format}, input);
      EXPECT_EQ(r.exit_code, 0) << r.err;
      EXPECT_EQ(r.out, "");
      EXPECT_EQ(r.err, "moro-cli: note: no configurations read\n");
    }
  }
}

TEST(Stdin, QTakesPrecedenceOverStdin) {
  const auto r = run_cli({"jacobian", k2R, "--q=0,0", "--format=json"}, "garbage\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(records(r.out).size(), 1u);
}

TEST(Stdin, ATerminalOnStdinGetsInstructionsAndExit2) {
  for (const std::string cmd : {"fk", "jacobian"}) {
    const auto r = moro::test::run_cli_tty({cmd, k2R}, 10);
    EXPECT_EQ(error_problems(r, 2, {"--q", "stdin"}), "") << cmd;
  }
  const auto pj = moro::test::run_cli_tty({"point-jacobian", k2R, "--link=1", "--point=0,0,0"}, 10);
  EXPECT_EQ(error_problems(pj, 2, {"--q", "stdin"}), "");
  // With --q the terminal is not read at all.
  const auto q = moro::test::run_cli_tty({"jacobian", k2R, "--q=0,0", "--format=json"}, 10);
  EXPECT_EQ(q.exit_code, 0) << q.err;
  EXPECT_EQ(lines(q.out).size(), 1u);
}

// In a live pipeline each result goes out once the tool has read all the input there is, not only
// when 64 KiB have piled up or the input ends.
TEST(Stdin, ResultsFlowBeforeTheInputEnds) {
  int in[2], out[2];
  ASSERT_EQ(pipe(in), 0);
  ASSERT_EQ(pipe(out), 0);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    dup2(in[0], 0);
    dup2(out[1], 1);
    for (int fd : {in[0], in[1], out[0], out[1]}) close(fd);
    std::string exe = moro::test::cli_path(), cmd = "jacobian", robot = k2R, fmt = "--format=json";
    char* argv[] = {exe.data(), cmd.data(), robot.data(), fmt.data(), nullptr};
    execv(exe.c_str(), argv);
    _exit(127);
  }
  close(in[0]);
  close(out[1]);
  signal(SIGPIPE, SIG_IGN);
  ASSERT_EQ(write(in[1], "0 0\n", 4), 4);
  // The first record arrives while stdin is still open (10 s at most).
  std::string got;
  char buf[4096];
  pollfd p{out[0], POLLIN, 0};
  while (got.find('\n') == std::string::npos && poll(&p, 1, 10000) > 0) {
    const ssize_t n = read(out[0], buf, sizeof buf);
    if (n <= 0) break;
    got.append(buf, static_cast<size_t>(n));
  }
  close(in[1]);
  for (ssize_t n; (n = read(out[0], buf, sizeof buf)) > 0;) (void)n;
  close(out[0]);
  int status = 0;
  kill(pid, SIGKILL);  // in case it hangs; harmless once it has exited
  waitpid(pid, &status, 0);
  ASSERT_EQ(lines(got).size(), 1u) << got;
  EXPECT_EQ(json::parse(lines(got)[0]).at("q"), json::parse("[0,0]"));
}

}  // namespace unity_test_stdin
