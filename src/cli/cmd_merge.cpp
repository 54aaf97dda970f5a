// moro-cli merge: shard outputs (sweep --shard=K/N, map --shard=K/N; JSON, one document per
// line) put together into exactly what one process would have printed.
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>

#include "atomic_file.hpp"
#include "commands.hpp"
#include "errors.hpp"
#include "map_merge.hpp"
#include "picture.hpp"
#include "record_sink.hpp"
#include "sweep_report.hpp"

namespace moro::cli {

namespace {
struct MergeOptions {
  std::vector<std::string> files;
  std::string format = "json";
  int precision = 0;
  std::string output;
  std::string size = "800x600";
  bool log_scale = false;
  CLI::Option* size_option = nullptr;
};

struct MergeInput {
  nlohmann::json doc;
  std::string source;  // FILE:LINE
};

void read_documents(std::istream& in, const std::string& name, std::vector<MergeInput>& out) {
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    MergeInput i{nlohmann::json(), name + ":" + std::to_string(n)};
    try {
      i.doc = nlohmann::json::parse(line);
    } catch (const nlohmann::json::exception& e) {
      // nlohmann's text without its "[json.exception...]" tag and, for syntax errors, with the
      // byte position (the line is the record).
      std::string reason = e.what();
      reason = reason.substr(reason.find(']') + 1);
      reason = reason.substr(reason.find_first_not_of(' '));
      if (const auto* p = dynamic_cast<const nlohmann::json::parse_error*>(&e)) {
        const size_t colon = reason.find(": ");
        reason = "at byte " + std::to_string(p->byte) + ": " +
                 (colon == std::string::npos ? reason : reason.substr(colon + 2));
      }
      throw ConfigError(i.source + ": expected one JSON document per line, got '" +
                        line.substr(0, 40) + (line.size() > 40 ? "...'" : "'") + " (" + reason +
                        ")");
    }
    if (!i.doc.is_object())
      throw ConfigError(i.source + ": expected a JSON object (a shard's output), got " +
                        std::string(i.doc.type_name()));
    out.push_back(std::move(i));
  }
  if (in.bad()) throw std::runtime_error(name + ": read error");
}

// The first top-level key of two specs that differs, for the message.
std::string first_difference(const nlohmann::json& a, const nlohmann::json& b) {
  for (auto it = a.begin(); it != a.end(); ++it)
    if (!b.contains(it.key()) || b.at(it.key()) != it.value())
      return it.key() + " " + it.value().dump().substr(0, 60) + " vs " +
             (b.contains(it.key()) ? b.at(it.key()).dump().substr(0, 60) : "none");
  for (auto it = b.begin(); it != b.end(); ++it)
    if (!a.contains(it.key())) return it.key() + " none vs " + it.value().dump().substr(0, 60);
  return "";
}

std::string merge_sweeps(const std::vector<MergeInput>& inputs, const MergeOptions& o) {
  std::vector<SweepReport> reports;
  for (const MergeInput& in : inputs) {
    try {
      reports.push_back(report_from_document(in.doc));
    } catch (const std::runtime_error& e) {
      throw ConfigError(in.source + ": " + e.what());
    }
  }
  const SweepReport& first = reports.front();
  std::vector<int> seen_at(static_cast<size_t>(first.shard->n) + 1, -1);
  for (size_t i = 0; i < reports.size(); ++i) {
    const SweepReport& r = reports[i];
    if (r.shard->n != first.shard->n)
      throw UsageError(inputs[i].source + ": shard " + r.shard->text() + " is not of the " +
                       std::to_string(first.shard->n) + " shards of " + inputs[0].source);
    const std::string diff = first_difference(first.spec, r.spec);
    if (!diff.empty())
      throw UsageError(inputs[i].source + ": not a shard of the same sweep as " + inputs[0].source +
                       ": " + diff);
    int& at = seen_at[static_cast<size_t>(r.shard->k)];
    if (at >= 0)
      throw UsageError(inputs[i].source + ": shard " + r.shard->text() + " repeated (also " +
                       inputs[static_cast<size_t>(at)].source + ")");
    at = static_cast<int>(i);
  }
  std::string missing;
  int count = 0;
  for (long long k = 1; k <= first.shard->n; ++k)
    if (seen_at[static_cast<size_t>(k)] < 0) {
      if (++count <= 5) missing += (missing.empty() ? "" : ", ") + Shard{k, first.shard->n}.text();
    }
  if (count)
    throw UsageError("missing " + std::to_string(count) + " of " + std::to_string(first.shard->n) +
                     " shards: " + missing + (count > 5 ? ", ..." : ""));
  for (size_t i = 1; i < reports.size(); ++i)
    if (reports[i].summary.voxel != first.summary.voxel ||
        reports[i].summary.origin != first.summary.origin)
      throw ConfigError(inputs[i].source +
                        ": \"sketch.workspace\": expected the voxel edge and origin of " +
                        inputs[0].source + ", got others");
  SweepReport merged = reports.front();
  merged.shard.reset();
  for (size_t i = 1; i < reports.size(); ++i) {
    merged.summary.merge(reports[i].summary);
    merged.q_of.insert(reports[i].q_of.begin(), reports[i].q_of.end());
  }
  merged.summary.finish();
  try {
    return o.format == "table" ? sweep_table(merged, o.precision) : sweep_json(merged, o.precision);
  } catch (const nlohmann::json::exception&) {  // only if report_from_document missed a case
    throw ConfigError(inputs[0].source + ": a malformed \"sketch.spec\"");
  } catch (const std::out_of_range&) {
    throw ConfigError(inputs[0].source + ": a malformed \"sketch\"");
  }
}

// ".json" in any case, as picture extensions are.
bool is_json_path(const std::string& path) {
  if (path.size() <= 5) return false;
  std::string ext = path.substr(path.size() - 5);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".json";
}

void run(const MergeOptions& o) {
  // Picture options without a picture would be ignored: refused before anything is read.
  if ((o.size_option->count() || o.log_scale) && picture_format(o.output).empty())
    throw UsageError(std::string(o.log_scale ? "--log" : "--size") +
                     ": only with a picture --output (.png, .svg or .pdf) of map shards");
  std::vector<MergeInput> inputs;
  std::vector<std::string> files = o.files;
  if (files.empty()) files.push_back("-");
  // A terminal on stdin would wait for typed JSON: refuse, as for the missing --q elsewhere.
  if (std::find(files.begin(), files.end(), "-") != files.end() && isatty(0))
    throw UsageError(
        "no input on stdin (a terminal): give shard output FILEs, or pipe them in (see "
        "'moro-cli merge --help')");
  for (const std::string& f : files) {
    if (f == "-") {
      read_documents(std::cin, "stdin", inputs);
      continue;
    }
    std::ifstream in(f, std::ios::binary);
    if (!in) throw std::runtime_error(f + ": cannot be read");
    read_documents(in, f, inputs);
  }
  if (inputs.empty()) throw ConfigError(files.front() + ": no shard outputs to merge (empty)");
  const bool maps = is_map_document(inputs.front().doc);
  for (const MergeInput& in : inputs) {
    // Neither kind: not a shard at all (exit 4, like a line that is not JSON); the other kind:
    // shards that do not belong together (exit 2, like another seed).
    if (!is_map_document(in.doc) && !is_sweep_document(in.doc))
      throw ConfigError(in.source +
                        ": expected a sweep or map shard (JSON output with --shard), got an "
                        "object without their keys");
    if (is_map_document(in.doc) != maps)
      throw UsageError(in.source + ": expected a " + (maps ? "map" : "sweep") + " shard like " +
                       inputs.front().source + ", got a " + (maps ? "sweep" : "map") + " shard");
  }
  Output out;
  if (maps) {
    std::vector<nlohmann::json> docs;
    std::vector<std::string> sources;
    for (const MergeInput& in : inputs) {
      docs.push_back(in.doc);
      sources.push_back(in.source);
    }
    if (o.format == "table") throw UsageError("--format: table is for sweeps; maps merge to JSON");
    const std::string text = merge_maps(docs, sources, o.precision) + "\n";
    if (o.output.empty() || o.output == "-") {
      out.buffer() = text;
    } else if (!picture_format(o.output).empty()) {
      PictureOptions p;
      p.path = o.output;
      p.log_scale = o.log_scale;
      parse_picture_size(o.size, p);
      draw_map(text, p);
    } else if (is_json_path(o.output)) {
      write_file_atomically(o.output, text);
    } else {
      throw UsageError("--output: expected a .json, .png, .svg or .pdf file or '-', got '" +
                       o.output + "'");
    }
  } else {
    if (!o.output.empty()) throw UsageError("--output: only for map shards");
    out.buffer() = merge_sweeps(inputs, o);
  }
  out.commit();
  out.flush();
}
}  // namespace

void add_merge(CLI::App& app, Registry& registry) {
  auto o = std::make_shared<MergeOptions>();
  CLI::App* sub = app.add_subcommand(
      "merge", "put shard outputs of sweep or map (--shard=K/N) together into the whole result");
  sub->add_option("FILE", o->files,
                  "shard outputs, one JSON document per line (several per file are fine); none "
                  "or '-': stdin");
  sub->add_option("-f,--format", o->format,
                  "sweeps: json (what one process prints with --format=json) or table")
      ->check(CLI::IsMember({"json", "table"}))
      ->capture_default_str();
  sub->add_option("--precision", o->precision,
                  "significant digits of printed numbers, 1..17 (default: JSON round-trip, "
                  "tables 6)")
      ->check(CLI::Range(1, 17));
  sub->add_option("--output", o->output,
                  "maps: write the merged map to FILE (.json, or a .png/.svg/.pdf picture) "
                  "instead of stdout");
  o->size_option = sub->add_option("--size", o->size, "maps, with a picture --output: WxH")
                       ->capture_default_str();
  sub->add_flag("--log", o->log_scale, "maps, with a picture --output: log colour scale");
  sub->footer(
      "Every shard of the run must be there exactly once, and all must come from the same\n"
      "command (robot, task, seed, samples or grid, thresholds, ...), else exit 2 naming the\n"
      "FILE:LINE; a line that is not a shard's JSON output, or a damaged one, is exit 4. The\n"
      "merged sweep is byte for byte what one process prints (\"shard\": null). See\n"
      "docs/scaling.md.\n\n"
      "Examples:\n"
      "  moro-cli merge part1.json part2.json part3.json\n"
      "  cat part*.json | moro-cli merge --format=table\n"
      "  moro-cli merge map-part*.json --output=map.png");
  registry.push_back({sub, [o]() { run(*o); }});
}

}  // namespace moro::cli
