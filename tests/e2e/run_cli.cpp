#include "run_cli.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace moro::test {

namespace {
// In the forked child: replaces it with cli_path() args (exit 127 if that fails).
[[noreturn]] void exec_cli(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  std::string exe = cli_path();
  argv.push_back(exe.data());
  std::vector<std::string> copy = args;
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  execv(exe.c_str(), argv.data());
  _exit(127);
}

std::vector<std::string>& temp_files() {
  static std::vector<std::string> files;
  static bool registered = [] {
    std::atexit([] {
      for (const auto& f : temp_files()) ::unlink(f.c_str());
    });
    return true;
  }();
  (void)registered;
  return files;
}
}  // namespace

const std::string& cli_path() {
  static const std::string path = [] {
    const char* env = std::getenv("MORO_TEST_CLI");
    return std::string(env && *env ? env : MORO_CLI);
  }();
  return path;
}

CliResult run_cli(const std::vector<std::string>& args, const std::string& input,
                  double timeout_s) {
  int in_pipe[2], out_pipe[2], err_pipe[2];
  if (pipe(in_pipe) || pipe(out_pipe) || pipe(err_pipe)) throw std::runtime_error("pipe failed");
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    dup2(in_pipe[0], 0);
    dup2(out_pipe[1], 1);
    dup2(err_pipe[1], 2);
    for (int fd : {in_pipe[0], in_pipe[1], out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1]})
      close(fd);
    exec_cli(args);
  }
  close(in_pipe[0]);
  close(out_pipe[1]);
  close(err_pipe[1]);
  signal(SIGPIPE, SIG_IGN);
  fcntl(in_pipe[1], F_SETFL, O_NONBLOCK);
  CliResult r;
  size_t written = 0;
  int in_fd = in_pipe[1];
  if (input.empty()) {
    close(in_fd);
    in_fd = -1;
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int open_outputs = 2;
  bool out_open = true, err_open = true;
  char buf[65536];
  while (open_outputs > 0) {
    pollfd fds[3];
    int nfds = 0;
    int idx_out = -1, idx_err = -1, idx_in = -1;
    if (out_open) fds[idx_out = nfds++] = {out_pipe[0], POLLIN, 0};
    if (err_open) fds[idx_err = nfds++] = {err_pipe[0], POLLIN, 0};
    if (in_fd >= 0) fds[idx_in = nfds++] = {in_fd, POLLOUT, 0};
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      kill(pid, SIGKILL);
      break;
    }
    if (poll(fds, static_cast<nfds_t>(nfds), static_cast<int>(left.count())) < 0) break;
    auto drain = [&](int idx, int fd, std::string& dst, bool& open) {
      if (idx < 0 || !(fds[idx].revents & (POLLIN | POLLHUP | POLLERR))) return;
      const ssize_t n = read(fd, buf, sizeof buf);
      if (n > 0) {
        dst.append(buf, static_cast<size_t>(n));
      } else {
        open = false;
        --open_outputs;
      }
    };
    drain(idx_out, out_pipe[0], r.out, out_open);
    drain(idx_err, err_pipe[0], r.err, err_open);
    if (idx_in >= 0 && (fds[idx_in].revents & (POLLOUT | POLLERR | POLLHUP))) {
      const ssize_t n = write(in_fd, input.data() + written, input.size() - written);
      if (n > 0) written += static_cast<size_t>(n);
      if (n < 0 || written == input.size()) {
        close(in_fd);
        in_fd = -1;
      }
    }
  }
  if (in_fd >= 0) close(in_fd);
  close(out_pipe[0]);
  close(err_pipe[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

CliResult run_cli_tty(const std::vector<std::string>& args, double timeout_s) {
  int master = -1, slave = -1;
  if (openpty(&master, &slave, nullptr, nullptr, nullptr) != 0)
    throw std::runtime_error("openpty failed");
  int out_pipe[2], err_pipe[2];
  if (pipe(out_pipe) || pipe(err_pipe)) throw std::runtime_error("pipe failed");
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    dup2(slave, 0);
    dup2(out_pipe[1], 1);
    dup2(err_pipe[1], 2);
    for (int fd : {master, slave, out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1]}) close(fd);
    exec_cli(args);
  }
  close(slave);
  close(out_pipe[1]);
  close(err_pipe[1]);
  CliResult r;
  // Nothing is ever typed: a tool that waits for the terminal is killed at the deadline.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  bool out_open = true, err_open = true;
  char buf[4096];
  while (out_open || err_open) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      kill(pid, SIGKILL);
      break;
    }
    pollfd fds[2] = {{out_open ? out_pipe[0] : -1, POLLIN, 0},
                     {err_open ? err_pipe[0] : -1, POLLIN, 0}};
    if (poll(fds, 2, static_cast<int>(left.count())) < 0) break;
    for (int i = 0; i < 2; ++i) {
      if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const ssize_t n = read(fds[i].fd, buf, sizeof buf);
      if (n > 0)
        (i == 0 ? r.out : r.err).append(buf, static_cast<size_t>(n));
      else
        (i == 0 ? out_open : err_open) = false;
    }
  }
  close(out_pipe[0]);
  close(err_pipe[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  close(master);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

std::string error_problems(const CliResult& r, int code, const std::vector<std::string>& mentions,
                           const std::string& expected_out) {
  std::ostringstream why;
  if (r.exit_code != code) why << "exit " << r.exit_code << ", expected " << code << "; ";
  if (r.out != expected_out)
    why << "stdout is '" << r.out.substr(0, 300) << "', expected '" << expected_out.substr(0, 300)
        << "'; ";
  const std::string prefix = "moro-cli: error: ";
  if (r.err.rfind(prefix, 0) != 0) why << "stderr does not start with '" << prefix << "'; ";
  if (r.err.empty() || r.err.back() != '\n' || r.err.find('\n') != r.err.size() - 1)
    why << "stderr is not exactly one line; ";
  for (const auto& m : mentions)
    if (r.err.find(m) == std::string::npos) why << "stderr does not mention '" << m << "'; ";
  const std::string problems = why.str();
  return problems.empty() ? "" : problems + "stderr: " + r.err.substr(0, 500);
}

std::string robot(const std::string& file) {
  return std::string(MORO_SOURCE_DIR) + "/robots/" + file;
}

std::string temp_file(const std::string& content, const std::string& suffix) {
  std::string path = "/tmp/moro-test-XXXXXX" + suffix;
  const int fd = mkstemps(path.data(), static_cast<int>(suffix.size()));
  if (fd < 0) throw std::runtime_error("mkstemps failed");
  const ssize_t n = write(fd, content.data(), content.size());
  close(fd);
  if (n != static_cast<ssize_t>(content.size())) throw std::runtime_error("short write");
  temp_files().push_back(path);
  return path;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream is(text);
  std::string line;
  while (std::getline(is, line)) out.push_back(line);
  return out;
}

}  // namespace moro::test
