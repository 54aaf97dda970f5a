#include "expect.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "errors.hpp"
#include "stream.hpp"

namespace moro::cli {

using json = nlohmann::ordered_json;

void add_tolerance_options(CLI::App* sub, double& atol, double& rtol) {
  auto non_negative = CLI::Validator(
      [](std::string& s) -> std::string {
        try {
          size_t used = 0;
          const double v = std::stod(s, &used);
          if (used == s.size() && v >= 0 && std::isfinite(v)) return "";
        } catch (const std::exception&) {
        }
        return "expected a number >= 0, got '" + s.substr(0, 40) + "'";
      },
      "NONNEGATIVE");
  sub->add_option("--atol", atol, "--expect, diff: absolute tolerance of a number (default 1e-9)")
      ->check(non_negative);
  sub->add_option("--rtol", rtol,
                  "--expect, diff: relative tolerance, |got - want| <= atol + rtol * |want| "
                  "(default 0)")
      ->check(non_negative);
}

namespace {
std::string excerpt(const std::string& s) {
  return s.size() > 40 ? "'" + s.substr(0, 40) + "...'" : "'" + s + "'";
}
}  // namespace

std::vector<JsonRecord> read_json_lines(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::vector<JsonRecord> out;
  std::string l;
  long lineno = 0;
  while (std::getline(in, l)) {
    ++lineno;
    const size_t b = l.find_first_not_of(" \t\r");
    if (b == std::string::npos || l[b] == '#') continue;
    json j = json::parse(l, nullptr, false);
    if (j.is_discarded() || !j.is_object())
      throw ConfigError(path + ":" + std::to_string(lineno) +
                        ": expected a JSON object (one record per line), got " +
                        excerpt(l.substr(b)));
    out.push_back({lineno, std::move(j)});
  }
  if (in.bad()) throw std::runtime_error(path + ": read error");
  if (out.empty()) throw ConfigError(path + ": expected JSON Lines records, got none");
  return out;
}

std::unique_ptr<Expect> Expect::open(const std::string& path, const Tolerance& tol, bool json) {
  if (path.empty()) return nullptr;
  return std::unique_ptr<Expect>(new Expect(path, tol, json));
}

Expect::Expect(std::string path, const Tolerance& tol, bool json)
    : path_(std::move(path)), tol_(tol), records_(read_json_lines(path_)), report_(json) {}

namespace {
// "q" (required), "qd", "v" as number lists.
bool numbers(const json& j, const char* key, std::vector<double>& out) {
  const auto it = j.find(key);
  if (it == j.end()) return false;
  if (!it->is_array()) return false;
  out.clear();
  for (const json& x : *it) {
    if (!x.is_number()) return false;
    out.push_back(x.get<double>());
  }
  return true;
}
}  // namespace

bool Expect::next(ParsedLine& p, long& line, bool with_qd, bool with_v) {
  if (next_ == records_.size()) return false;
  const JsonRecord& r = records_[next_++];
  line = r.line;
  const std::string at = path_ + ":" + std::to_string(r.line);
  p.object = true;
  p.qd.reset();
  p.v.reset();
  if (!numbers(r.value, "q", p.q))
    throw ConfigError(at + ": expected a record with \"q\", a list of numbers, got " +
                      (r.value.contains("q") ? excerpt(r.value["q"].dump()) : "no \"q\""));
  // Only the keys this command takes as input: velocity prints "v" and velocity-ik "qd" as
  // results (null where undefined), which are not inputs.
  for (const char* key : {"qd", "v"}) {
    std::vector<double> v;
    if (!(key[0] == 'q' ? with_qd : with_v) || !r.value.contains(key)) continue;
    if (!numbers(r.value, key, v))
      throw ConfigError(at + ": expected \"" + key + "\" to be a list of numbers, got " +
                        excerpt(r.value[key].dump()));
    (key[0] == 'q' ? p.qd : p.v) = std::move(v);
  }
  return true;
}

void Expect::check(std::string& out, size_t from) {
  // The records are checked in order, after next() gave them (with --threads, some lines ahead).
  const JsonRecord& want = records_[checked_++];
  const json got = json::parse(out.begin() + static_cast<std::ptrdiff_t>(from), out.end());
  out.resize(from);
  report_.add(path_ + ":" + std::to_string(want.line), want.line,
              compare_records(want.value, got, tol_), out);
}

void Expect::finish(Output& out) {
  report_.summary(out.buffer());
  out.commit();
  out.flush();
  if (report_.differ())
    throw CheckFailed(std::to_string(report_.differ()) + " of " +
                      std::to_string(report_.records()) + " records differ from " + path_);
}

}  // namespace moro::cli

namespace moro::cli {

std::shared_ptr<Expect> open_expect(const CommonOptions& o) {
  if (o.expect.empty()) return nullptr;
  if (!o.q.empty())
    throw UsageError("--expect: expected no --q (the configurations come from the golden file)");
  if (o.fmt() == Format::Csv)
    throw UsageError("--expect: expected --format=table or json (the report's format), got csv");
  if (o.summary || o.summary_only)
    throw UsageError(
        "--expect: expected no --summary or --summary-only (the output is the comparison)");
  return Expect::open(o.expect, Tolerance{o.atol, o.rtol}, o.fmt() == Format::Json);
}

void expect_check(Expect& e, std::string& out, size_t from) {
  e.check(out, from);
}

void expect_finish(Expect& e, Output& out) {
  e.finish(out);
}

}  // namespace moro::cli
