// --threads=T on the streaming subcommands: for T = 2 and 3 the bytes on stdout and stderr and the
// exit status are those of T = 1 (which the other test files check against closed forms), in
// every format and with summaries, golden files, thresholds, limits and bad lines. The records'
// q are compared with the input here too, so a reordered or dropped record fails even if every
// T agreed.
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "run_cli.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_threads_cli {

namespace {
using moro::test::error_problems;
using moro::test::lines;
using moro::test::run_cli;
using nlohmann::json;

const std::string k2R = moro::test::robot("planar_2r.yaml");
const std::string kPuma = moro::test::robot("puma560.yaml");

std::string shortest(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

// `count` lines of `values` numbers uniform in [-3, 3] (seeded), with a comment and a blank line
// every 37 lines; `configs` gets each configuration line's first `keep` numbers.
std::string stream(int count, int values, std::vector<std::vector<double>>* configs = nullptr,
                   int keep = 0) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-3, 3);
  std::string s;
  for (int i = 0; i < count; ++i) {
    if (i % 37 == 5) s += "# a comment\n\n";
    std::vector<double> q;
    for (int j = 0; j < values; ++j) {
      q.push_back(u(rng));
      s += (j ? " " : "") + shortest(q.back());
    }
    s += "\n";
    if (configs) configs->emplace_back(q.begin(), q.begin() + (keep ? keep : values));
  }
  return s;
}

// What is different between T = 1 and T = threads for the same arguments and input.
std::string differences(std::vector<std::string> args, const std::string& input, int threads) {
  const auto one = run_cli(args, input);
  args.push_back("--threads=" + std::to_string(threads));
  const auto many = run_cli(args, input);
  std::string d;
  if (one.exit_code != many.exit_code)
    d += "exit " + std::to_string(one.exit_code) + " vs " + std::to_string(many.exit_code) + "; ";
  if (one.out != many.out)
    d += "stdout differs (" + std::to_string(one.out.size()) + " vs " +
         std::to_string(many.out.size()) + " bytes); ";
  if (one.err != many.err) d += "stderr '" + one.err + "' vs '" + many.err + "'; ";
  return d;
}

// The JSON records' "q", in order.
std::vector<std::vector<double>> echoed_q(const std::string& out) {
  std::vector<std::vector<double>> v;
  for (const auto& l : lines(out)) v.push_back(json::parse(l).at("q").get<std::vector<double>>());
  return v;
}

struct Case {
  std::vector<std::string> args;
  int values;  // per line
  int joints;  // echoed in "q"
};
std::vector<Case> streaming_commands() {
  return {{{"fk", kPuma, "--all-frames"}, 6, 6},
          {{"jacobian", kPuma, "--orientation=rpy"}, 6, 6},
          {{"point-jacobian", kPuma, "--link=6", "--point=0.1,0,0.05"}, 6, 6},
          {{"jacobian-dot", kPuma}, 12, 6},
          {{"rank", kPuma, "--ellipsoid"}, 6, 6},
          {{"nullspace", kPuma, "--task=position"}, 6, 6},
          {{"velocity", kPuma, "--qd=0.1,0.2,0.3,0.4,0.5,0.6"}, 6, 6},
          {{"velocity-ik", kPuma, "--v=0.1,0,0,0,0,0.2"}, 6, 6},
          {{"singularities", kPuma}, 6, 6}};
}
}  // namespace

TEST(ThreadsCli, EverySubcommandPrintsTheSameRecordsInInputOrder) {
  for (const Case& c : streaming_commands()) {
    std::vector<std::vector<double>> configs;
    const std::string input = stream(300, c.values, &configs, c.joints);
    std::vector<std::string> json_args = c.args;
    json_args.push_back("--format=json");
    auto t = json_args;
    t.push_back("--threads=2");
    const auto r = run_cli(t, input);
    ASSERT_EQ(r.exit_code, 0) << c.args[0] << ": " << r.err;
    EXPECT_EQ(echoed_q(r.out), configs) << c.args[0];
    for (int threads : {2, 3}) {
      EXPECT_EQ(differences(json_args, input, threads), "") << c.args[0] << " json T=" << threads;
      auto table = c.args;
      table.push_back("--summary");
      EXPECT_EQ(differences(table, input, threads), "") << c.args[0] << " table T=" << threads;
    }
    auto csv = c.args;
    csv.push_back("--format=csv");
    EXPECT_EQ(differences(csv, input, 2), "") << c.args[0] << " csv";
  }
}

// More lines than the blocks in flight hold, so blocks are reused; eight workers on fewer cores.
TEST(ThreadsCli, LongStreamsAndManyWorkers) {
  std::vector<std::vector<double>> configs;
  const std::string input = stream(5000, 2, &configs);
  const auto r = run_cli({"jacobian", k2R, "--format=json", "--threads=3"}, input);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(echoed_q(r.out), configs);
  EXPECT_EQ(differences({"jacobian", k2R, "--format=json"}, input, 3), "");
  EXPECT_EQ(differences({"rank", k2R, "--format=json", "--deg"}, input, 8), "");
  const auto all = run_cli({"fk", k2R, "--format=json", "--threads=0"}, input);
  EXPECT_EQ(all.out, run_cli({"fk", k2R, "--format=json"}, input).out);
}

TEST(ThreadsCli, SummariesThresholdsAndLimits) {
  const std::string input = stream(400, 6);
  for (int threads : {2, 3}) {
    EXPECT_EQ(differences({"rank", kPuma, "--format=json", "--summary"}, input, threads), "");
    EXPECT_EQ(differences({"rank", kPuma, "--summary-only"}, input, threads), "");
    EXPECT_EQ(differences({"jacobian", kPuma, "--format=json", "--summary-only"}, input, threads),
              "");
    // Violations: exit 1 naming the first violating line, on stderr.
    EXPECT_EQ(
        differences({"rank", kPuma, "--format=json", "--max-condition=20", "--fail-on-violation"},
                    input, threads),
        "");
    EXPECT_EQ(differences({"singularities", kPuma, "--min-sigma=0.05", "--fail-on-violation",
                           "--fail-if-singular"},
                          input, threads),
              "");
    EXPECT_EQ(differences({"velocity-ik", kPuma, "--v=1,0,0,0,0,0", "--tol=1e-9",
                           "--fail-if-unreachable", "--format=json"},
                          input, threads),
              "");
    // Notes on joint limits in tables, and --strict-limits stopping at the first one.
    EXPECT_EQ(differences({"fk", kPuma}, input, threads), "");
    EXPECT_EQ(differences({"fk", kPuma, "--format=json", "--strict-limits"}, input, threads), "");
  }
  const auto strict =
      run_cli({"fk", kPuma, "--format=json", "--strict-limits", "--threads=2"}, input);
  EXPECT_EQ(strict.exit_code, 4) << strict.err;
}

// A bad line in the middle: the records before it, nothing after it, its error alone (a later bad
// line of the same block, computed ahead, is not reported).
TEST(ThreadsCli, ABadLineEndsTheStreamAsOnOneThread) {
  std::vector<std::vector<double>> configs;
  std::string input =
      stream(150, 2, &configs) + "0.5 x\n" + stream(150, 2) + "1 2 3\n" + stream(500, 2);
  for (int threads : {2, 3}) {
    const auto r =
        run_cli({"jacobian", k2R, "--format=json", "--threads=" + std::to_string(threads)}, input);
    std::string before;
    for (const auto& l : lines(r.out)) before += l + "\n";
    EXPECT_EQ(error_problems(r, 4, {"stdin:"}, before), "");
    EXPECT_EQ(echoed_q(r.out), configs);
    EXPECT_EQ(differences({"jacobian", k2R, "--format=json"}, input, threads), "");
    EXPECT_EQ(differences({"rank", k2R}, input, threads), "");
    EXPECT_EQ(differences({"fk", k2R, "--format=csv"}, input, threads), "");
  }
  // The wrong count first, then a bad number.
  const std::string swapped = stream(200, 2) + "1 2 3\n" + "0.5 x\n";
  EXPECT_EQ(differences({"jacobian", k2R, "--format=json"}, swapped, 2), "");
  // A line longer than the limit, and a stream of nothing but comments.
  const std::string long_line = stream(20, 2) + std::string((1 << 20) + 10, '1') + "\n";
  EXPECT_EQ(differences({"fk", k2R, "--format=json"}, long_line, 2), "");
  EXPECT_EQ(differences({"fk", k2R, "--format=json"}, "# nothing\n\n", 2), "");
  EXPECT_EQ(differences({"fk", k2R, "--format=json"}, "", 2), "");
}

TEST(ThreadsCli, GoldenFilesGiveTheSameReport) {
  const std::string input = stream(300, 6);
  auto golden = run_cli({"rank", kPuma, "--format=json"}, input).out;
  ASSERT_FALSE(golden.empty());
  // Spoil one record's rank in the middle: exit 1 and the same report for every T.
  const size_t at = golden.find("\"rank\":", golden.size() / 2);
  ASSERT_NE(at, std::string::npos);
  golden[at + 7] = golden[at + 7] == '6' ? '5' : '6';
  const std::string file = moro::test::temp_file(golden, ".jsonl");
  for (int threads : {2, 3}) {
    EXPECT_EQ(differences({"rank", kPuma, "--expect=" + file}, "", threads), "");
    EXPECT_EQ(differences({"rank", kPuma, "--expect=" + file, "--format=json"}, "", threads), "");
  }
  const auto r = run_cli({"rank", kPuma, "--expect=" + file, "--threads=2"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
}

TEST(ThreadsCli, BadThreadCountsAreUsageErrors) {
  for (const char* bad : {"--threads=-1", "--threads=x", "--threads=1025", "--threads=1.5"}) {
    const auto r = run_cli({"rank", k2R, "--q=0,0", bad});
    EXPECT_EQ(error_problems(r, 2, {"--threads"}), "") << bad;
  }
}

// A bad line among lines that arrived together, with stdin left open (the tool writes what it
// has read before reading on): the records before it, its error, and the exit at once.
TEST(ThreadsCli, ABadLineInALivePipeline) {
  std::vector<std::vector<double>> configs;
  const std::string input = stream(9, 2, &configs) + "0.5 x\n" + stream(300, 2);
  int in[2], out[2];
  ASSERT_EQ(pipe(in), 0);
  ASSERT_EQ(pipe(out), 0);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    dup2(in[0], 0);
    dup2(out[1], 1);
    for (int fd : {in[0], in[1], out[0], out[1]}) close(fd);
    std::string exe = moro::test::cli_path(), cmd = "jacobian", robot = k2R, fmt = "--format=json",
                threads = "--threads=2";
    char* argv[] = {exe.data(), cmd.data(), robot.data(), fmt.data(), threads.data(), nullptr};
    execv(exe.c_str(), argv);
    _exit(127);
  }
  close(in[0]);
  close(out[1]);
  signal(SIGPIPE, SIG_IGN);
  ASSERT_EQ(write(in[1], input.data(), input.size()), static_cast<ssize_t>(input.size()));
  std::string got;
  char buf[4096];
  pollfd p{out[0], POLLIN, 0};
  while (poll(&p, 1, 10000) > 0) {  // until the tool exits (stdout closes), 10 s at most
    const ssize_t n = read(out[0], buf, sizeof buf);
    if (n <= 0) break;
    got.append(buf, static_cast<size_t>(n));
  }
  close(in[1]);
  close(out[0]);
  int status = 0;
  kill(pid, SIGKILL);  // in case it hangs; harmless once it has exited
  waitpid(pid, &status, 0);
  EXPECT_EQ(echoed_q(got), configs);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 4) << status;
}

// A live pipeline with two workers: the first record arrives while stdin is still open.
TEST(ThreadsCli, ResultsFlowBeforeTheInputEnds) {
  int in[2], out[2];
  ASSERT_EQ(pipe(in), 0);
  ASSERT_EQ(pipe(out), 0);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    dup2(in[0], 0);
    dup2(out[1], 1);
    for (int fd : {in[0], in[1], out[0], out[1]}) close(fd);
    std::string exe = moro::test::cli_path(), cmd = "rank", robot = k2R, fmt = "--format=json",
                threads = "--threads=2";
    char* argv[] = {exe.data(), cmd.data(), robot.data(), fmt.data(), threads.data(), nullptr};
    execv(exe.c_str(), argv);
    _exit(127);
  }
  close(in[0]);
  close(out[1]);
  signal(SIGPIPE, SIG_IGN);
  std::string got;
  char buf[4096];
  // One line at a time: each record arrives before the next line is written (10 s at most).
  for (const char* line : {"0 0\n", "0 1\n", "# no record\n1 1\n"}) {
    const size_t want = lines(got).size() + 1;
    ASSERT_GT(write(in[1], line, std::char_traits<char>::length(line)), 0);
    pollfd p{out[0], POLLIN, 0};
    while (lines(got).size() < want && poll(&p, 1, 10000) > 0) {
      const ssize_t n = read(out[0], buf, sizeof buf);
      if (n <= 0) break;
      got.append(buf, static_cast<size_t>(n));
    }
    EXPECT_EQ(lines(got).size(), want) << "no record while stdin is open after " << line;
  }
  close(in[1]);
  for (ssize_t n; (n = read(out[0], buf, sizeof buf)) > 0;) got.append(buf, static_cast<size_t>(n));
  close(out[0]);
  int status = 0;
  kill(pid, SIGKILL);  // in case it hangs; harmless once it has exited
  waitpid(pid, &status, 0);
  EXPECT_EQ(echoed_q(got), (std::vector<std::vector<double>>{{0, 0}, {0, 1}, {1, 1}})) << got;
}

}  // namespace unity_test_threads_cli
