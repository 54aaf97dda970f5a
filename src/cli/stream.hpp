// The stream driver of every per-configuration subcommand. A subcommand gives it a command
// object with a Record type and two things, "compute this record" and "write it":
//
//   struct Cmd : StreamHooks {
//     using Record = ...;                 // per-record results and the workspace to compute them
//     Record make_record() const;         // per worker (kMaxBatch of them), reused throughout
//     void compute(const Input&, Record&) const;                           // no output
//     void write_json(const Input&, const Record&, JsonWriter&) const;     // fields after "q"
//     void write_table(const Input&, const Record&, std::string&) const;   // lines after the
//     header
//     // optional (StreamHooks has no-op defaults):
//     InputKeys keys() const;             // per-record "qd"/"v" a JSON line may carry
//     std::string table_preamble() const; // once per run, before the first table record
//     struct Observation {...};           // what observe needs of a record (small: with
//     Observation observation(const Input&, const Record&) const;  // --threads, one per line
//     void observe(const Input&, const Observation&);  // in flight), in input order, after the
//                                                      // record is written
//     void finish();                      // after the last record (checks such as --fail-if-...)
//     static constexpr int kMaxBatch = K; // with int batch() const (<= K, per run): above 1,
//                                         // compute_batch(ins, records, count), 2 <= count <=
//                                         // batch(), computes that many lines at once (as
//                                         // compute() on each in turn), on one thread too
//   };
//
// run_stream(common, robot, cmd) does the rest, for --q or each stdin line, in order:
//   read (LineReader) -> parse (configuration.hpp grammar) -> validate (count, finite, caps,
//   --deg, joint limits) -> compute -> write: JSON {"q": ..., <write_json>, "outside_limits"}
//   or a table header, limits note and <write_table> -> commit to the sink -> observe.
// Features of the whole stream plug in at one place each:
//   --format=csv  run_stream: the JSON record, converted into a CSV row (csv_writer.hpp);
//   --expect=FILE expect.hpp: for_each_input takes the golden records as its input, and
//                 run_stream hands each record's JSON text to expect_check (always JSON then);
//   --summary     run_stream: a tally next to cmd.observe, printed before cmd.finish();
//   --threads=T   run_stream/for_each_block: blocks of lines are parsed, validated, computed and
//                 formatted on T threads (compute and write_* are const; each line has its own
//                 Input and Observation, each thread its own Record), then written, committed and
//                 observed in input order by the reading thread, so the output, notes and errors
//                 do not depend on T;
//   --frame       not a stream feature: JacobianAt::compute (jacobian_at.hpp), used by every
//                 Jacobian command, plus its option in the target option group.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "colour.hpp"
#include "common_options.hpp"
#include "csv_writer.hpp"
#include "json_writer.hpp"
#include "moro/robot.hpp"
#include "record_sink.hpp"
#include "summary.hpp"

namespace moro::cli {

// One configuration of the stream and what came with it.
struct Input {
  Eigen::VectorXd given;                 // as given (degrees with --deg)
  Eigen::VectorXd q;                     // radians / length units
  std::optional<Eigen::VectorXd> qd, v;  // from a JSON line {"q":..., "qd"/"v": ...} (or the
                                         // 2n-number line, qd_after_q), as given
  long line = 0;                         // stdin line number, 0 for --q
  const std::string* file = nullptr;     // the --expect FILE the line is in, else stdin
  std::vector<int> outside_limits;       // 1-based joints outside the robot's limits
  // "stdin:LINE", "FILE:LINE" or "--q", for messages.
  std::string where() const;
};

// Per-record values a JSON line may carry instead of an option; size 0: not read.
struct InputKeys {
  int qd_size = 0;  // "qd" (n joint rates), velocity
  int v_size = 0;   // "v" (m task values), velocity-ik
  // The option gives a value for records without one; else such a record is an error.
  bool qd_option = false;
  bool v_option = false;
  // A stdin line of 2n numbers (not a JSON object) is q then qd (qd_size n), jacobian-dot.
  bool qd_after_q = false;
};

// Lines a command computes at once, at most (Cmd::kMaxBatch).
constexpr int kMaxStreamBatch = 8;

struct StreamHooks {
  static constexpr int kMaxBatch = 1;
  int batch() const { return 1; }
  InputKeys keys() const { return {}; }
  std::string table_preamble() const { return ""; }
  struct Observation {};
  template <class Record>
  Observation observation(const Input&, const Record&) const {
    return {};
  }
  void observe(const Input&, const Observation&) {}
  void finish() {}
};

// --expect (expect.hpp): null without it.
class Expect;
std::shared_ptr<Expect> open_expect(const CommonOptions& o);
void expect_check(Expect& e, std::string& out, size_t from);
void expect_finish(Expect& e, Output& out);

// Calls `each` for --q or every configuration on stdin, in order, committing what it appends to
// `out` after each; a bad configuration flushes the records before it and throws ConfigError
// naming its line. Writes "moro-cli: note: no configurations read" on stderr for none.
// With `expect`, the configurations are its golden records instead.
void for_each_input(const CommonOptions& o, const Robot& robot, const InputKeys& keys, Output& out,
                    Expect* expect, const std::function<void(const Input&)>& each);

// --threads: the per-block half of run_stream, one per block of lines (reused from block to
// block). compute(i, in, worker) computes and formats the block's line i, appending its record
// text (JSON or table) to `text` and, with a summary of a table, its JSON to `scratch`.
class BlockWork {
 public:
  virtual ~BlockWork() = default;
  // On thread `worker` (0 .. threads-1; the calling thread is 0), which owns its Records.
  virtual void compute(size_t i, const Input& in, int worker) = 0;
  // How many lines compute_batch takes at once (1 .. kMaxStreamBatch).
  virtual int batch() const { return 1; }
  // Lines first .. first + count - 1 (count <= batch()), as compute() on each in turn; ends[k]:
  // the sizes of text and scratch after line first + k's record. Returns how many lines are
  // complete: count, or the failing line's index with its exception in `error`.
  virtual size_t compute_batch(size_t first, const Input* const* in, int count, int worker,
                               size_t* text_ends, size_t* scratch_ends, std::exception_ptr& error);
  std::string text, scratch;

 protected:
  // step(k) for k < count, noting the sizes of text and scratch after each; stops at the first
  // step that throws: returns its index, its exception in `error` (else count).
  template <class Step>
  size_t each_line(int count, size_t* text_ends, size_t* scratch_ends, std::exception_ptr& error,
                   Step step) {
    for (int k = 0; k < count; ++k) {
      try {
        step(k);
      } catch (...) {
        error = std::current_exception();
        return static_cast<size_t>(k);
      }
      text_ends[k] = text.size();
      scratch_ends[k] = scratch.size();
    }
    return static_cast<size_t>(count);
  }
};

// for_each_input on `threads` (>= 1) threads, the calling one included (it reads and writes, and
// computes blocks while it would wait): stdin lines (or --expect records) go in blocks to
// workers, which call BlockWork::compute for each; then `each(work, i, in, text, scratch)` runs on
// the calling thread for every record in input order (text/scratch: what compute(i) appended)
// and commits what it appended to `out`. Errors, flushing (before a read that would wait) and the
// "no configurations read" note are those of for_each_input: a bad line's error is thrown once
// every record before it is written; nothing after it is. Memory: a few blocks per worker.
void for_each_block(const CommonOptions& o, const Robot& robot, const InputKeys& keys, Output& out,
                    Expect* expect, int threads,
                    const std::function<std::unique_ptr<BlockWork>()>& make_work,
                    const std::function<void(BlockWork&, size_t, const Input&, std::string_view,
                                             std::string_view)>& each);

// "robot: NAME (n joints)   q = [...]" with round-trip digits (or --precision), "(deg)" and the
// stdin line; then "note: q2 outside its limits" where that applies.
std::string table_header(const Robot& robot, const CommonOptions& o, const Input& in);

// One block's records as text, and their Observations; the Records are Cmd::kMaxBatch per worker
// (hot in its cache), shared by every block.
template <class Cmd>
class StreamBlockWork : public BlockWork {
 public:
  using Record = typename Cmd::Record;
  using Records = std::vector<std::unique_ptr<Record>>;  // kMaxBatch per worker, made on use
  static_assert(1 <= Cmd::kMaxBatch && Cmd::kMaxBatch <= kMaxStreamBatch);
  StreamBlockWork(const Cmd& cmd, const CommonOptions& o, const Robot& robot, Records& records,
                  bool json, bool json_to_scratch, bool table)
      : cmd_(cmd),
        o_(o),
        robot_(robot),
        records_(records),
        json_(json || json_to_scratch),
        table_(table),
        w_(json_to_scratch ? scratch : text, o.precision) {}

  void compute(size_t i, const Input& in, int worker) override {
    Record& r = record(worker, 0);
    cmd_.compute(in, r);
    write(i, in, r);
  }
  int batch() const override { return std::min(cmd_.batch(), Cmd::kMaxBatch); }
  size_t compute_batch(size_t first, const Input* const* in, int count, int worker,
                       size_t* text_ends, size_t* scratch_ends,
                       std::exception_ptr& error) override {
    if constexpr (Cmd::kMaxBatch > 1) {
      if (count < 2)
        return BlockWork::compute_batch(first, in, count, worker, text_ends, scratch_ends, error);
      Record* r[Cmd::kMaxBatch];
      for (int k = 0; k < count; ++k) r[k] = &record(worker, k);
      try {
        cmd_.compute_batch(in, r, count);
      } catch (...) {
        // Nothing is written yet: one by one, so that the lines before the failing one are
        // complete.
        return BlockWork::compute_batch(first, in, count, worker, text_ends, scratch_ends, error);
      }
      return each_line(count, text_ends, scratch_ends, error,
                       [&](int k) { write(first + static_cast<size_t>(k), *in[k], *r[k]); });
    }
    return BlockWork::compute_batch(first, in, count, worker, text_ends, scratch_ends, error);
  }
  const typename Cmd::Observation& observation(size_t i) const { return observations_[i]; }

 private:
  // Worker's record `slot` (0 .. kMaxBatch-1), made on first use.
  Record& record(int worker, int slot) {
    std::unique_ptr<Record>& r = records_[static_cast<size_t>(worker * Cmd::kMaxBatch + slot)];
    if (!r) r.reset(new Record(cmd_.make_record()));  // Records may be immovable
    return *r;
  }
  void write(size_t i, const Input& in, const Record& r) {
    if (json_) {
      w_.begin_object().key("q").vector(in.given);
      cmd_.write_json(in, r, w_);
      if (!in.outside_limits.empty()) w_.key("outside_limits").integers(in.outside_limits);
      w_.end_object().end_line();
    }
    if (table_) {
      text += table_header(robot_, o_, in);
      cmd_.write_table(in, r, text);
    }
    if (observations_.size() <= i) observations_.resize(i + 1);
    observations_[i] = cmd_.observation(in, r);
  }

  const Cmd& cmd_;
  const CommonOptions& o_;
  const Robot& robot_;
  Records& records_;
  bool json_, table_;
  JsonWriter w_;
  std::vector<typename Cmd::Observation> observations_;
};

template <class Cmd>
void run_stream_threads(const CommonOptions& o, const Robot& robot, Cmd& cmd, int threads) {
  Output out;
  const std::shared_ptr<Expect> expect = open_expect(o);
  const bool json = expect || o.fmt() != Format::Table;
  Summary summary(o, json);
  std::optional<CsvWriter> csv;
  if (o.fmt() == Format::Csv && !expect) csv.emplace();
  const bool table = !json && summary.records();
  bool first = true;
  const Cmd& c = cmd;
  typename StreamBlockWork<Cmd>::Records records(static_cast<size_t>(threads * Cmd::kMaxBatch));
  colour::enabled();  // decided once, on this thread: the workers only read it (tables)
  for_each_block(
      o, robot, cmd.keys(), out, expect.get(), threads,
      [&]() -> std::unique_ptr<BlockWork> {
        return std::make_unique<StreamBlockWork<Cmd>>(
            c, o, robot, records, json && summary.records(), summary.to_scratch(), table);
      },
      [&](BlockWork& work, size_t i, const Input& in, std::string_view text,
          std::string_view scratch) {
        std::string& s = out.buffer();
        const size_t start = s.size();
        if (table && first) s += cmd.table_preamble();
        first = false;
        s.append(text);
        if (json && summary.records()) {
          if (expect) expect_check(*expect, s, start);
          if (csv) csv->convert(s, start, in.line);
        }
        if (summary.on())
          summary.add(summary.to_scratch() ? scratch : std::string_view(s).substr(start), in.line);
        cmd.observe(in, static_cast<StreamBlockWork<Cmd>&>(work).observation(i));
      });
  summary.finish(out, o.precision);
  if (expect) expect_finish(*expect, out);
  cmd.finish();
}

template <class Cmd>
void run_stream(const CommonOptions& o, const Robot& robot, Cmd& cmd) {
  // One configuration (--q) has nothing to share out. A command that computes lines in batches
  // takes the block path on one thread too (lines are batched within a block).
  const int threads = o.q.empty() ? o.stream_threads() : 1;
  if (threads > 1 || (o.q.empty() && cmd.batch() > 1))
    return run_stream_threads(o, robot, cmd, threads);
  Output out;
  JsonWriter w(out.buffer(), o.precision);
  const std::shared_ptr<Expect> expect = open_expect(o);  // refuses --summary with --expect
  const bool json = expect || o.fmt() != Format::Table;   // CSV rows come from JSON records
  Summary summary(o, json);                               // refuses --summary with CSV
  JsonWriter scratch(summary.scratch(), o.precision);
  std::optional<CsvWriter> csv;
  if (o.fmt() == Format::Csv && !expect) csv.emplace();
  typename Cmd::Record record = cmd.make_record();
  bool first = true;
  for_each_input(o, robot, cmd.keys(), out, expect.get(), [&](const Input& in) {
    cmd.compute(in, record);
    const size_t start = out.buffer().size();
    if (json || summary.on()) {
      JsonWriter& jw = summary.to_scratch() ? scratch : w;
      jw.begin_object().key("q").vector(in.given);
      cmd.write_json(in, record, jw);
      if (!in.outside_limits.empty()) jw.key("outside_limits").integers(in.outside_limits);
      jw.end_object().end_line();
      if (expect) expect_check(*expect, out.buffer(), start);
      if (csv) csv->convert(out.buffer(), start, in.line);
    }
    if (!json && summary.records()) {
      std::string& s = out.buffer();
      if (first) s += cmd.table_preamble();
      s += table_header(robot, o, in);
      cmd.write_table(in, record, s);
    }
    first = false;
    if (summary.on())
      summary.add(summary.to_scratch() ? std::string_view(summary.scratch())
                                       : std::string_view(out.buffer()).substr(start),
                  in.line);
    cmd.observe(in, cmd.observation(in, record));
  });
  summary.finish(out, o.precision);
  if (expect) expect_finish(*expect, out);
  cmd.finish();
}

}  // namespace moro::cli
