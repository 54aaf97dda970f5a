#include "stream.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>

#include "configuration.hpp"
#include "errors.hpp"
#include "expect.hpp"
#include "line_reader.hpp"
#include "table.hpp"

namespace moro::cli {

std::string Input::where() const {
  return line ? (file ? *file : std::string("stdin")) + ":" + std::to_string(line)
              : std::string("--q");
}

namespace {
// Joint values (and rates) beyond this magnitude are refused, as the robot's lengths are:
// keeps every result finite.
constexpr double kMaxMagnitude = 1e100;

bool is_comment_or_blank(const char*& b, const char* e) {
  while (b < e && (*b == ' ' || *b == '\t' || *b == '\r')) ++b;
  return b == e || *b == '#';
}

// Turns one parsed line into `in` (everything but the line number), or throws ConfigError.
class Validator {
 public:
  Validator(const CommonOptions& o, const Robot& robot, const InputKeys& keys)
      : o_(o), robot_(robot), keys_(keys), unit_(joint_unit(robot, o.deg)) {}

  void operator()(const ParsedLine& p, Input& in) const {
    const int n = robot_.dof();
    const int count = static_cast<int>(p.q.size());
    // InputKeys::qd_after_q: a plain stdin line of 2n numbers is q then qd.
    const bool pair = keys_.qd_after_q && in.line && !p.object;
    const bool split = pair && count == 2 * n;
    if (!split && (count != n || (pair && !keys_.qd_option)))
      throw ConfigError(in.where() + ": expected " + expected_values(pair) +
                        (in.line ? std::string() : " for " + o_.robot_path) + ", got " +
                        std::to_string(count));
    for (int i = 0; i < n; ++i)
      if (std::abs(p.q[static_cast<size_t>(i)]) > kMaxMagnitude)
        throw ConfigError(in.where() + ": expected joint values of magnitude <= 1e100, got q" +
                          std::to_string(i + 1) + " = " + number_text(p.q[static_cast<size_t>(i)]));
    in.given = Eigen::Map<const Eigen::VectorXd>(p.q.data(), n);
    in.q = in.given.cwiseProduct(unit_);
    if (split)
      tail_rates(p.q, n, in);
    else
      rates(p.qd, keys_.qd_size, keys_.qd_option, "qd", "joint rates", in, in.qd);
    rates(p.v, keys_.v_size, keys_.v_option, "v", "task velocity values", in, in.v);
    limits(in);
  }

 private:
  void rates(const std::optional<std::vector<double>>& given, int size, bool option,
             const char* key, const char* what, const Input& in,
             std::optional<Eigen::VectorXd>& out) const {
    // Messages only: "stdin:LINE" is built when something is wrong, not per record.
    auto at = [&in] { return in.where(); };
    out.reset();
    if (size == 0) return;
    if (!given) {
      if (!option)
        throw ConfigError(at() + ": expected \"" + key + "\" in a JSON line {\"q\": [...], \"" +
                          key + "\": [...]} or --" + key + ", got neither");
      return;
    }
    if (static_cast<int>(given->size()) != size)
      throw ConfigError(at() + ": expected " + std::to_string(size) + " " + what + " in \"" + key +
                        "\", got " + std::to_string(given->size()));
    for (size_t i = 0; i < given->size(); ++i)
      if (std::abs((*given)[i]) > kMaxMagnitude)
        throw ConfigError(at() + ": expected \"" + key + "\" values of magnitude <= 1e100, got " +
                          number_text((*given)[i]) + " at position " + std::to_string(i + 1));
    out = Eigen::Map<const Eigen::VectorXd>(given->data(), size);
  }

  // "2 joint values", or for a line that may hold q then qd "4 numbers (2 joint values, then 2
  // joint rates; or 2 with --qd)".
  std::string expected_values(bool pair) const {
    const std::string n = std::to_string(robot_.dof());
    if (!pair) return n + " joint values";
    return std::to_string(2 * robot_.dof()) + " numbers (" + n + " joint values, then " + n +
           " joint rates" + (keys_.qd_option ? "; or " + n + " with --qd)" : ")");
  }

  // The n joint rates after the n joint values of a plain line.
  void tail_rates(const std::vector<double>& values, int n, Input& in) const {
    for (int i = n; i < 2 * n; ++i)
      if (std::abs(values[static_cast<size_t>(i)]) > kMaxMagnitude)
        throw ConfigError(in.where() + ": expected joint rates of magnitude <= 1e100, got qd" +
                          std::to_string(i - n + 1) + " = " +
                          number_text(values[static_cast<size_t>(i)]));
    if (!in.qd || in.qd->size() != n) in.qd.emplace(n);  // reused from record to record
    *in.qd = Eigen::Map<const Eigen::VectorXd>(values.data() + n, n);
  }

  // Outside: beyond a limit by more than 1e-12 * max(1, |limit|) (radians / length).
  void limits(Input& in) const {
    in.outside_limits.clear();
    for (int j = 1; j <= robot_.dof(); ++j) {
      const auto& l = robot_.joint(j).limits;
      if (!l) continue;
      const double x = in.q(j - 1);
      if (x >= l->lo - 1e-12 * std::max(1.0, std::abs(l->lo)) &&
          x <= l->hi + 1e-12 * std::max(1.0, std::abs(l->hi)))
        continue;
      in.outside_limits.push_back(j);
      if (o_.strict_limits) {
        const double u = unit_(j - 1);
        throw ConfigError(in.where() + ": q" + std::to_string(j) + " = " +
                          number_text(in.given(j - 1)) + " outside its limits [" +
                          number_text(l->lo / u) + ", " + number_text(l->hi / u) + "]" +
                          (u != 1.0 ? " (deg)" : "") + " (--strict-limits)");
      }
    }
  }

  const CommonOptions& o_;
  const Robot& robot_;
  InputKeys keys_;
  Eigen::VectorXd unit_;
};
}  // namespace

namespace {
// Whether the robot file is standard input itself: '-', /dev/stdin, or the same open file.
bool reads_stdin(const std::string& path) {
  if (path == "-") return true;
  struct stat a, b;
  return ::stat(path.c_str(), &a) == 0 && ::fstat(STDIN_FILENO, &b) == 0 && a.st_dev == b.st_dev &&
         a.st_ino == b.st_ino;
}

// Configurations can come from stdin only if the robot file does not, and if stdin is not a
// terminal (a forgotten --q would wait for typing).
void check_stdin_is_configurations(const CommonOptions& o) {
  if (reads_stdin(o.robot_path))
    throw UsageError("ROBOT '" + o.robot_path +
                     "' reads the robot file from stdin, so configurations cannot come from "
                     "there too: pass --q=Q");
  if (isatty(STDIN_FILENO))
    throw UsageError(
        "no configuration given: pass --q=Q, or pipe configurations on stdin, one per line "
        "(e.g. printf '0 0 0 0 0 0\\n' | moro-cli jacobian ROBOT)");
}

}  // namespace

void for_each_input(const CommonOptions& o, const Robot& robot, const InputKeys& keys, Output& out,
                    Expect* expect, const std::function<void(const Input&)>& each) {
  const Validator validate(o, robot, keys);
  Grammar g;
  g.qd = keys.qd_size > 0;
  g.v = keys.v_size > 0;
  ParsedLine parsed;
  Input in;
  auto run = [&]() {
    try {
      each(in);
    } catch (...) {
      out.rollback();
      throw;
    }
    out.commit();
  };
  try {
    if (!o.q.empty()) {
      // CLI11 lets "--q --format=json" take the next option as the value.
      if (o.q.rfind("--", 0) == 0)
        throw UsageError("--q: expected joint values, got the option '" + o.q.substr(0, 40) + "'");
      g.expressions = true;
      g.qd = g.v = false;  // --q is one configuration; rates come from their options
      std::vector<bool> degree_fields;
      if (o.deg)
        for (int j = 1; j <= robot.dof(); ++j) degree_fields.push_back(robot.is_revolute(j));
      g.degree_fields = &degree_fields;
      const std::string err = parse_line(o.q.data(), o.q.data() + o.q.size(), g, parsed);
      if (!err.empty()) throw ConfigError("--q: " + err);
      in.line = 0;
      validate(parsed, in);
      run();
      out.flush();
      return;
    }
    if (expect) {
      in.file = &expect->path();
      while (expect->next(parsed, in.line, keys.qd_size > 0, keys.v_size > 0)) {
        validate(parsed, in);
        run();
      }
      out.flush();
      return;
    }
    check_stdin_is_configurations(o);
    LineReader reader(STDIN_FILENO, [&out] { out.flush(); });
    const char* b;
    const char* e;
    bool too_long;
    long lineno = 0, count = 0;
    while (reader.next(b, e, too_long)) {
      ++lineno;
      if (too_long)
        throw ConfigError("stdin:" + std::to_string(lineno) +
                          ": expected a configuration, got a line longer than " +
                          std::to_string(kMaxLine) + " bytes");
      if (is_comment_or_blank(b, e)) continue;
      in.line = lineno;
      const std::string err = parse_line(b, e, g, parsed);
      if (!err.empty()) throw ConfigError(in.where() + ": " + err);
      validate(parsed, in);
      run();
      ++count;
    }
    out.flush();
    if (count == 0) std::fputs("moro-cli: note: no configurations read\n", stderr);
  } catch (...) {
    out.flush();  // the complete records before the bad one
    throw;
  }
}

size_t BlockWork::compute_batch(size_t first, const Input* const* in, int count, int worker,
                                size_t* text_ends, size_t* scratch_ends,
                                std::exception_ptr& error) {
  return each_line(count, text_ends, scratch_ends, error,
                   [&](int k) { compute(first + static_cast<size_t>(k), *in[k], worker); });
}

namespace {
// --threads: a block of stdin lines (or --expect records) and what the workers made of them.
// Lines are copied out of the reader's buffer, which moves on; a block holds at most kBlockLines
// lines or about kBlockBytes of line text, so memory stays a few blocks per worker.
constexpr size_t kBlockLines = 128;
constexpr size_t kBlockBytes = 1 << 18;

struct Block {
  struct Line {
    long line = 0;
    size_t begin = 0, end = 0;  // the line's text in `lines` (not with --expect)
    std::exception_ptr error;   // found by the reader (a line too long, a read error): thrown
                                // in its place, after the lines before it
    ParsedLine parsed;          // --expect: given by the reader; else parsed by the worker
    Input in;
    size_t text_end = 0, scratch_end = 0;  // the record's end in work->text / work->scratch
  };
  std::vector<Line> lines;
  size_t used = 0;
  std::string text;  // the lines' text
  std::unique_ptr<BlockWork> work;
  size_t good = 0;           // lines computed; an error stops the block at lines[good]
  std::exception_ptr error;  // of lines[good] when good < used
  bool ready = false;        // computed: the writer may read it (guarded by the mutex)

  Line& add(long line) {
    if (used == lines.size()) lines.emplace_back();
    Line& l = lines[used++];
    l.line = line;
    l.error = nullptr;
    return l;
  }
};

// Workers 1 .. threads-1 take submitted blocks in order; the calling thread (worker 0) reads,
// submits and writes them, and computes the oldest waiting block itself rather than wait.
class BlockPipeline {
 public:
  BlockPipeline(int threads, const std::function<void(Block&, int)>& compute) : compute_(compute) {
    for (int i = 1; i < threads; ++i) workers_.emplace_back([this, i] { work(i); });
  }
  ~BlockPipeline() {
    {
      std::lock_guard<std::mutex> lock(m_);
      stop_ = true;
    }
    todo_cv_.notify_all();
    for (std::thread& t : workers_) t.join();
  }
  void submit(Block* b) {
    {
      std::lock_guard<std::mutex> lock(m_);
      b->ready = false;
      todo_.push_back(b);
    }
    todo_cv_.notify_one();
  }
  // Returns once `b` is computed, computing waiting blocks meanwhile.
  void wait(Block* b) {
    std::unique_lock<std::mutex> lock(m_);
    while (!b->ready) {
      if (todo_.empty()) {
        done_cv_.wait(lock);
        continue;
      }
      Block* t = todo_.front();
      todo_.pop_front();
      lock.unlock();
      compute_(*t, 0);
      lock.lock();
      t->ready = true;
    }
  }
  bool ready(Block* b) {
    std::lock_guard<std::mutex> lock(m_);
    return b->ready;
  }

 private:
  void work(int worker) {
    for (;;) {
      Block* b;
      {
        std::unique_lock<std::mutex> lock(m_);
        todo_cv_.wait(lock, [this] { return stop_ || !todo_.empty(); });
        if (stop_) return;
        b = todo_.front();
        todo_.pop_front();
      }
      compute_(*b, worker);
      {
        std::lock_guard<std::mutex> lock(m_);
        b->ready = true;
      }
      done_cv_.notify_all();
    }
  }
  std::function<void(Block&, int)> compute_;
  std::mutex m_;
  std::condition_variable todo_cv_, done_cv_;
  std::deque<Block*> todo_;
  bool stop_ = false;
  std::vector<std::thread> workers_;
};
}  // namespace

void for_each_block(const CommonOptions& o, const Robot& robot, const InputKeys& keys, Output& out,
                    Expect* expect, int threads,
                    const std::function<std::unique_ptr<BlockWork>()>& make_work,
                    const std::function<void(BlockWork&, size_t, const Input&, std::string_view,
                                             std::string_view)>& each) {
  const Validator validate(o, robot, keys);
  Grammar g;
  g.qd = keys.qd_size > 0;
  g.v = keys.v_size > 0;
  const std::string* file = expect ? &expect->path() : nullptr;
  // Per worker, for every line of a block in order: parse, validate, compute and format (up to
  // batch() lines at once); the first error ends the block (the lines after it are never
  // reported).
  auto compute = [&](Block& b, int worker) {
    BlockWork& w = *b.work;
    w.text.clear();
    w.scratch.clear();
    b.good = 0;
    b.error = nullptr;
    const int batch = std::clamp(w.batch(), 1, kMaxStreamBatch);
    const Input* ins[kMaxStreamBatch];
    size_t text_ends[kMaxStreamBatch], scratch_ends[kMaxStreamBatch];
    while (b.good < b.used) {
      int count = 0;
      std::exception_ptr error;
      for (; count < batch && b.good + static_cast<size_t>(count) < b.used; ++count) {
        Block::Line& l = b.lines[b.good + static_cast<size_t>(count)];
        try {
          if (l.error) std::rethrow_exception(l.error);
          l.in.line = l.line;
          l.in.file = file;
          if (!expect) {
            const std::string err =
                parse_line(b.text.data() + l.begin, b.text.data() + l.end, g, l.parsed);
            if (!err.empty()) throw ConfigError(l.in.where() + ": " + err);
          }
          validate(l.parsed, l.in);
        } catch (...) {
          error = std::current_exception();
          break;
        }
        ins[count] = &l.in;
      }
      std::exception_ptr failed;
      const size_t done =
          w.compute_batch(b.good, ins, count, worker, text_ends, scratch_ends, failed);
      for (size_t k = 0; k < done; ++k, ++b.good) {
        b.lines[b.good].text_end = text_ends[k];
        b.lines[b.good].scratch_end = scratch_ends[k];
      }
      if (failed) {
        b.error = failed;
        return;
      }
      if (error) {
        b.error = error;
        return;
      }
    }
  };

  std::vector<std::unique_ptr<Block>> blocks;  // every block made, at most `limit`
  std::vector<Block*> free;
  std::deque<Block*> queued;  // submitted, in input order
  const size_t limit = 4 * static_cast<size_t>(threads);
  long count = 0;
  BlockPipeline pipeline(threads, compute);

  // Writes the oldest submitted block (waiting for it), in order; throws its error.
  auto write_oldest = [&]() {
    Block* b = queued.front();
    pipeline.wait(b);
    queued.pop_front();
    size_t text = 0, scratch = 0;
    for (size_t i = 0; i < b->good; ++i) {
      const Block::Line& l = b->lines[i];
      try {
        each(*b->work, i, l.in, std::string_view(b->work->text).substr(text, l.text_end - text),
             std::string_view(b->work->scratch).substr(scratch, l.scratch_end - scratch));
      } catch (...) {
        out.rollback();
        throw;
      }
      out.commit();
      ++count;
      text = l.text_end;
      scratch = l.scratch_end;
    }
    if (b->error) std::rethrow_exception(b->error);
    b->used = 0;
    b->text.clear();
    free.push_back(b);
  };
  Block* cur = nullptr;
  auto current = [&]() -> Block& {
    if (cur) return *cur;
    if (free.empty() && blocks.size() < limit) {
      blocks.push_back(std::make_unique<Block>());
      blocks.back()->work = make_work();
      free.push_back(blocks.back().get());
    }
    while (free.empty()) write_oldest();
    cur = free.back();
    free.pop_back();
    return *cur;
  };
  auto submit = [&]() {
    if (!cur) return;
    if (cur->used == 0) {
      free.push_back(cur);
    } else {
      pipeline.submit(cur);
      queued.push_back(cur);
    }
    cur = nullptr;
    while (!queued.empty() && pipeline.ready(queued.front())) write_oldest();
  };
  // Everything read so far goes out (a live pipeline sees each result before the next read).
  auto drain = [&]() {
    submit();
    while (!queued.empty()) write_oldest();
    out.flush();
  };

  try {
    if (expect) {
      for (;;) {
        Block& b = current();
        Block::Line& l = b.add(0);
        bool more;
        try {
          more = expect->next(l.parsed, l.line, keys.qd_size > 0, keys.v_size > 0);
        } catch (...) {
          l.error = std::current_exception();
          break;
        }
        if (!more) {
          --b.used;
          break;
        }
        if (b.used == kBlockLines) submit();
      }
      drain();
      return;
    }
    check_stdin_is_configurations(o);
    // An error the idle drain throws is a bad line's, to pass on as it is, not a read error.
    bool drain_failed = false;
    LineReader reader(STDIN_FILENO, [&] {
      try {
        drain();
      } catch (...) {
        drain_failed = true;
        throw;
      }
    });
    const char* lb;
    const char* le;
    bool too_long = false;
    long lineno = 0;
    for (;;) {
      bool more;
      try {
        more = reader.next(lb, le, too_long);
      } catch (...) {
        if (drain_failed) throw;
        current().add(lineno + 1).error = std::current_exception();
        break;
      }
      if (!more) break;
      ++lineno;
      if (too_long) {
        current().add(lineno).error = std::make_exception_ptr(ConfigError(
            "stdin:" + std::to_string(lineno) + ": expected a configuration, got a line longer " +
            "than " + std::to_string(kMaxLine) + " bytes"));
        break;
      }
      if (is_comment_or_blank(lb, le)) continue;
      Block& b = current();
      Block::Line& l = b.add(lineno);
      l.begin = b.text.size();
      b.text.append(lb, le);
      l.end = b.text.size();
      if (b.used == kBlockLines || b.text.size() >= kBlockBytes) submit();
    }
    drain();
    if (count == 0) std::fputs("moro-cli: note: no configurations read\n", stderr);
  } catch (...) {
    out.flush();  // the complete records before the bad one
    throw;
  }
}

std::string table_header(const Robot& robot, const CommonOptions& o, const Input& in) {
  std::string h = "robot: " + (robot.name().empty() ? o.robot_path : robot.name()) + " (" +
                  std::to_string(robot.dof()) + (robot.dof() == 1 ? " joint" : " joints") +
                  ")   q = " + format_configuration(in.given, o.precision) +
                  (o.deg ? " (deg)" : "");
  if (in.line) h += "   [stdin line " + std::to_string(in.line) + "]";
  h += "\n";
  if (!in.outside_limits.empty()) {
    h += "note: ";
    for (size_t i = 0; i < in.outside_limits.size(); ++i)
      h += (i ? ", q" : "q") + std::to_string(in.outside_limits[i]);
    h += in.outside_limits.size() == 1 ? " outside its limits\n" : " outside their limits\n";
  }
  return h;
}

}  // namespace moro::cli
