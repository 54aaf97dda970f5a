#include "helper_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace moro::cli {

namespace {
struct Fd {
  int fd = -1;
  ~Fd() { reset(); }
  void reset() {
    if (fd >= 0) ::close(fd);
    fd = -1;
  }
};

// Reads what is there into `to`; closes the pipe at EOF.
void drain(Fd& pipe, std::string& to) {
  char buf[65536];
  const ssize_t n = ::read(pipe.fd, buf, sizeof buf);
  if (n > 0)
    to.append(buf, static_cast<size_t>(n));
  else if (n == 0 || (errno != EINTR && errno != EAGAIN))
    pipe.reset();
}
}  // namespace

HelperRun run_helper(const std::string& exe, const std::vector<std::string>& args,
                     const std::string& input) {
  int in[2], out[2], err[2];
  if (::pipe2(in, O_CLOEXEC) != 0)
    throw std::runtime_error("pipe: " + std::string(strerror(errno)));
  Fd in_r{in[0]}, in_w{in[1]};
  if (::pipe2(out, O_CLOEXEC) != 0)
    throw std::runtime_error("pipe: " + std::string(strerror(errno)));
  Fd out_r{out[0]}, out_w{out[1]};
  if (::pipe2(err, O_CLOEXEC) != 0)
    throw std::runtime_error("pipe: " + std::string(strerror(errno)));
  Fd err_r{err[0]}, err_w{err[1]};

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in_r.fd, STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, out_w.fd, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err_w.fd, STDERR_FILENO);
  std::vector<std::string> argv_text{exe};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = ::posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) throw std::runtime_error("cannot run " + exe + ": " + strerror(spawned));
  in_r.reset();
  out_w.reset();
  err_w.reset();

  // A helper that exits early makes write() fail with EPIPE; blocked, SIGPIPE cannot end us.
  sigset_t pipe_signal, old_mask;
  sigemptyset(&pipe_signal);
  sigaddset(&pipe_signal, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_signal, &old_mask);
  ::fcntl(in_w.fd, F_SETFL, O_NONBLOCK);
  HelperRun run;
  size_t written = 0;
  if (input.empty()) in_w.reset();
  while (out_r.fd >= 0 || err_r.fd >= 0) {
    pollfd fds[3];
    nfds_t n = 0;
    for (const Fd* f : {&out_r, &err_r})
      if (f->fd >= 0) fds[n++] = {f->fd, POLLIN, 0};
    if (in_w.fd >= 0) fds[n++] = {in_w.fd, POLLOUT, 0};
    if (::poll(fds, n, -1) < 0) {
      if (errno == EINTR) continue;
      // Without poll we cannot drain the pipes, and a helper blocked on a full one would never
      // exit: end it, so that waitpid below returns.
      ::kill(pid, SIGKILL);
      out_r.reset();
      err_r.reset();
      break;
    }
    for (nfds_t k = 0; k < n; ++k) {
      if (!fds[k].revents) continue;
      if (fds[k].fd == out_r.fd)
        drain(out_r, run.out);
      else if (fds[k].fd == err_r.fd)
        drain(err_r, run.err);
      else {
        const ssize_t w = ::write(in_w.fd, input.data() + written, input.size() - written);
        if (w > 0) written += static_cast<size_t>(w);
        if ((w < 0 && errno != EINTR && errno != EAGAIN) || written == input.size()) in_w.reset();
      }
    }
  }
  in_w.reset();
  const timespec no_wait{0, 0};
  sigset_t pending;
  if (sigpending(&pending) == 0 && sigismember(&pending, SIGPIPE))
    sigtimedwait(&pipe_signal, nullptr, &no_wait);
  pthread_sigmask(SIG_SETMASK, &old_mask, nullptr);

  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return run;
}

namespace {
std::vector<std::string> helper_dirs() {
  if (const char* dir = std::getenv("MORO_CLI_HELPER_DIR"); dir && *dir) return {dir};
  std::string exe(4096, '\0');
  const ssize_t n = ::readlink("/proc/self/exe", exe.data(), exe.size());
  if (n <= 0) return {};
  exe.resize(static_cast<size_t>(n));
  const std::string dir = exe.substr(0, exe.rfind('/'));
  return {dir, dir + "/../libexec/moro-cli"};
}
}  // namespace

std::string find_helper(const std::string& name, std::string* searched) {
  if (searched) searched->clear();
  for (const std::string& dir : helper_dirs()) {
    const std::string exe = dir + "/" + name;
    if (::access(exe.c_str(), X_OK) == 0) return exe;
    if (searched) *searched += (searched->empty() ? "" : ", ") + dir;
  }
  return "";
}

}  // namespace moro::cli
