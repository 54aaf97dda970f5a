// docs/cli.md must stay true: every command in its ```sh blocks runs from the source tree with the
// exit status it states (`# exit N`, else 0) and, where a ```text block follows, prints exactly
// that; every option of `moro-cli COMMAND --help` is documented (with its default) under that
// command; every documented option exists; every JSON key the examples print is documented.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "e2e/run_cli.hpp"
#include "markdown_anchor.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_docs_cli {

namespace {

using moro::test::lines;

struct Block {
  std::string lang;
  std::vector<std::string> body;
  std::string section;         // the "## " heading it is under
  int line = 0;                // line number of the opening fence
  size_t indent = 0;           // of the fence
  bool follows_block = false;  // only blank lines since the previous block's closing fence
};

struct Doc {
  std::vector<Block> blocks;
  std::map<std::string, std::string> sections;  // heading -> text of the section
};

Doc read_doc() {
  std::ifstream in(MORO_SOURCE_DIR "/docs/cli.md");
  std::stringstream ss;
  ss << in.rdbuf();
  Doc doc;
  std::string section;
  Block* open = nullptr;
  bool only_blank_since_block = false;
  int lineno = 0;
  for (const std::string& l : lines(ss.str())) {
    ++lineno;
    const size_t indent = l.find_first_not_of(' ');
    const bool fence = indent != std::string::npos && l.compare(indent, 3, "```") == 0;
    if (open) {
      if (fence) {
        open = nullptr;
        only_blank_since_block = true;
      } else {
        // Lines of an indented block (inside a list item) lose the fence's indentation.
        const size_t strip =
            std::min(open->indent, indent == std::string::npos ? l.size() : indent);
        open->body.push_back(l.substr(strip));
      }
      continue;
    }
    if (fence) {
      Block b;
      b.lang = l.substr(indent + 3);
      b.section = section;
      b.line = lineno;
      b.indent = indent;
      b.follows_block = only_blank_since_block;
      doc.blocks.push_back(b);
      open = &doc.blocks.back();
      continue;
    }
    if (l.rfind("## ", 0) == 0) section = l.substr(3);
    doc.sections[section] += l + "\n";
    if (l.find_first_not_of(' ') != std::string::npos) only_blank_since_block = false;
  }
  return doc;
}

// "## `moro-cli rank`" -> "rank"; empty for other headings.
std::string command_of(const std::string& heading) {
  static const std::regex re("^`moro-cli ([a-z-]+)`$");
  std::smatch m;
  return std::regex_match(heading, m, re) ? m[1].str() : "";
}

// `text` mentions the option `name` (e.g. "--q") as a whole token, not as the start of "--qd".
bool mentions_option(const std::string& text, const std::string& name) {
  auto is_name_char = [](char c) { return (c >= 'a' && c <= 'z') || c == '-'; };
  for (size_t p = text.find(name); p != std::string::npos; p = text.find(name, p + 1)) {
    const bool start_ok = p == 0 || !is_name_char(text[p - 1]);
    const bool end_ok = p + name.size() == text.size() || !is_name_char(text[p + name.size()]);
    if (start_ok && end_ok) return true;
  }
  return false;
}

struct Example {
  std::string command;
  int expected_exit = 0;
  const Block* block = nullptr;
  const Block* output = nullptr;  // the ```text block shown as its output, if any
};

struct Run {
  int exit_code = -1;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A running example: `command` under sh -c from the source tree, moro-cli on the PATH, stdin
// /dev/null, stdout and stderr into temporary files.
struct Child {
  pid_t pid = -1;
  char out_path[32] = "/tmp/moro_docs_out_XXXXXX";
  char err_path[32] = "/tmp/moro_docs_err_XXXXXX";
};

void start(const std::string& command, Child& c) {
  const int out_fd = mkstemp(c.out_path), err_fd = mkstemp(c.err_path);
  if (out_fd < 0 || err_fd < 0) return;
  const std::string cli = moro::test::cli_path();
  const char* old_path = std::getenv("PATH");
  const std::string path = cli.substr(0, cli.rfind('/')) + ":" + (old_path ? old_path : "/bin");
  c.pid = fork();
  if (c.pid == 0) {
    const int in_fd = open("/dev/null", O_RDONLY);
    dup2(in_fd, 0);
    dup2(out_fd, 1);
    dup2(err_fd, 2);
    setenv("PATH", path.c_str(), 1);
    if (chdir(MORO_SOURCE_DIR) != 0) _exit(126);
    alarm(30);  // a hanging example fails the test instead of stalling it
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(out_fd);
  close(err_fd);
}

Run finish(Child& c) {
  Run r;
  if (c.pid <= 0) return r;
  int status = 0;
  waitpid(c.pid, &status, 0);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(c.out_path);
  r.err = slurp(c.err_path);
  unlink(c.out_path);
  unlink(c.err_path);
  return r;
}

// The commands of the ```sh blocks: lines joined at a trailing '\', comment lines skipped.
std::vector<Example> examples(const Doc& doc) {
  static const std::regex exit_re("#\\s*exit\\s+([0-9]+)\\s*$");
  std::vector<Example> out;
  for (size_t i = 0; i < doc.blocks.size(); ++i) {
    const Block& b = doc.blocks[i];
    if (b.lang != "sh") continue;
    std::vector<Example> here;
    std::string pending;
    for (const std::string& l : b.body) {
      if (pending.empty() && (l.empty() || l[0] == '#')) continue;
      if (!l.empty() && l.back() == '\\') {
        pending += l.substr(0, l.size() - 1);
        continue;
      }
      Example e;
      e.command = pending + l;
      e.block = &b;
      std::smatch m;
      if (std::regex_search(e.command, m, exit_re)) e.expected_exit = std::stoi(m[1].str());
      here.push_back(e);
      pending.clear();
    }
    if (here.size() == 1 && i + 1 < doc.blocks.size() && doc.blocks[i + 1].lang == "text" &&
        doc.blocks[i + 1].follows_block)
      here[0].output = &doc.blocks[i + 1];
    out.insert(out.end(), here.begin(), here.end());
  }
  return out;
}

// Whether `actual` matches `expected`, where an expected line "..." matches any run of lines.
bool matches(const std::vector<std::string>& expected, size_t e,
             const std::vector<std::string>& actual, size_t a) {
  if (e == expected.size()) return a == actual.size();
  if (expected[e] == "...") {
    for (size_t k = a; k <= actual.size(); ++k)
      if (matches(expected, e + 1, actual, k)) return true;
    return false;
  }
  return a < actual.size() && expected[e] == actual[a] && matches(expected, e + 1, actual, a + 1);
}

struct Ran {
  Example example;
  Run run;
};

const Doc& doc() {
  static const Doc d = read_doc();
  return d;
}

// Every example, run once for all the tests below.
const std::vector<Ran>& all_runs() {
  static const std::vector<Ran> runs = [] {
    const std::vector<Example> ex = examples(doc());
    std::vector<Ran> r(ex.size());
    std::vector<Child> children(ex.size());
    // A few at a time: the examples are short, so their wall time is mostly process start-up.
    constexpr size_t kInFlight = 4;
    for (size_t i = 0; i < ex.size(); ++i) {
      if (i >= kInFlight) r[i - kInFlight].run = finish(children[i - kInFlight]);
      r[i].example = ex[i];
      start(ex[i].command, children[i]);
    }
    for (size_t i = ex.size() > kInFlight ? ex.size() - kInFlight : 0; i < ex.size(); ++i)
      r[i].run = finish(children[i]);
    return r;
  }();
  return runs;
}

// Subcommand names from `moro-cli --help` (run once).
const std::vector<std::string>& subcommands() {
  static const std::vector<std::string> names = [] {
    const auto r = moro::test::run_cli({"--help"});
    std::vector<std::string> out;
    bool in_list = false;
    static const std::regex re("^  ([a-z][a-z-]*)\\s");
    for (const std::string& l : lines(r.out)) {
      if (l == "Subcommands:") in_list = true;
      std::smatch m;
      if (in_list && std::regex_search(l, m, re)) out.push_back(m[1].str());
      if (in_list && l.empty() && !out.empty()) break;
    }
    return out;
  }();
  return names;
}

struct HelpOption {
  std::string name;           // "--format"
  std::string default_value;  // "table", or empty
};

// The options `moro-cli SUB --help` declares: lines "  [-h,]--name [TYPE[:CHECK][=DEFAULT]]".
const std::vector<HelpOption>& help_options(const std::string& sub) {
  static std::map<std::string, std::vector<HelpOption>> cache;
  if (cache.count(sub)) return cache[sub];
  const auto r = moro::test::run_cli({sub, "--help"});
  EXPECT_EQ(r.exit_code, 0) << sub;
  static const std::regex re("^  (?:-[a-zA-Z],)?(--[a-z][a-z-]*)(?: (\\S+))?");
  std::vector<HelpOption> out;
  for (const std::string& l : lines(r.out)) {
    std::smatch m;
    if (!std::regex_search(l, m, re)) continue;
    HelpOption o{m[1].str(), ""};
    const std::string type = m[2].str();
    if (type.find('=') != std::string::npos) o.default_value = type.substr(type.rfind('=') + 1);
    out.push_back(o);
  }
  return cache[sub] = out;
}

// The table rows of `text` whose first cell names `option`.
std::vector<std::string> option_rows(const std::string& text, const std::string& option) {
  std::vector<std::string> rows;
  for (const std::string& l : lines(text)) {
    if (l.rfind("| ", 0) != 0) continue;
    const std::string first = l.substr(0, l.find('|', 1));
    if (mentions_option(first, option)) rows.push_back(l);
  }
  return rows;
}

void collect_keys(const nlohmann::json& j, std::set<std::string>& keys) {
  if (j.is_object())
    for (auto it = j.begin(); it != j.end(); ++it) {
      keys.insert(it.key());
      collect_keys(it.value(), keys);
    }
  else if (j.is_array())
    for (const auto& v : j) collect_keys(v, keys);
}

TEST(DocsCli, EveryExampleRunsWithItsStatedExitCode) {
  const auto& runs = all_runs();
  ASSERT_GE(runs.size(), 30u) << "docs/cli.md lost its examples";
  for (const Ran& r : runs)
    EXPECT_EQ(r.run.exit_code, r.example.expected_exit)
        << "docs/cli.md:" << r.example.block->line << ": " << r.example.command
        << "\nstderr: " << r.run.err;
}

TEST(DocsCli, ShownOutputIsWhatTheCommandPrints) {
  int compared = 0;
  for (const Ran& r : all_runs()) {
    if (!r.example.output) continue;
    ++compared;
    const std::vector<std::string> actual = lines(r.run.out + r.run.err);
    EXPECT_TRUE(matches(r.example.output->body, 0, actual, 0))
        << "docs/cli.md:" << r.example.output->line << ": the output shown for\n  "
        << r.example.command << "\nis not what it prints:\n"
        << r.run.out << r.run.err;
  }
  EXPECT_GE(compared, 10);
}

TEST(DocsCli, CommandsOutsideShBlocksAreSynopses) {
  // A "moro-cli ..." line that would not be run must hold a placeholder (ROBOT, COMMAND).
  static const std::regex placeholder("\\b[A-Z]{2,}\\b");
  for (const Block& b : doc().blocks) {
    if (b.lang == "sh") continue;
    for (const std::string& l : b.body) {
      const std::string t = l.substr(std::min(l.size(), l.find_first_not_of(' ')));
      if (t.rfind("moro-cli ", 0) == 0) {
        EXPECT_TRUE(std::regex_search(t, placeholder))
            << "docs/cli.md:" << b.line << ": '" << t
            << "' looks like an example but is not in a ```sh block, so it is never run";
      }
    }
  }
}

TEST(DocsCli, EveryHelpOptionIsDocumentedUnderItsCommand) {
  const std::vector<std::string> subs = subcommands();
  ASSERT_GE(subs.size(), 8u);
  std::map<std::string, std::vector<HelpOption>> options;
  std::map<std::string, int> count;
  for (const std::string& s : subs)
    for (const HelpOption& o : options[s] = help_options(s)) ++count[o.name];
  std::map<std::string, std::string> section_of;
  for (const auto& [heading, text] : doc().sections)
    if (!command_of(heading).empty()) section_of[command_of(heading)] = text;
  const std::string& common = doc().sections.at("Common options");
  for (const std::string& s : subs) {
    ASSERT_TRUE(section_of.count(s)) << "docs/cli.md has no section '## `moro-cli " << s << "`'";
    for (const HelpOption& o : options[s]) {
      // Options most subcommands share are documented once, under "Common options", unless
      // the command's own section documents its variant (check's --format).
      const bool is_common = count[o.name] > 1 && !option_rows(common, o.name).empty() &&
                             option_rows(section_of[s], o.name).empty();
      const std::string& text = is_common ? common : section_of[s];
      const std::string where = is_common ? "Common options" : "moro-cli " + s;
      const std::vector<std::string> rows = option_rows(text, o.name);
      EXPECT_FALSE(rows.empty()) << "`moro-cli " << s << " --help` lists " << o.name
                                 << ", but no option table row of docs/cli.md section '" << where
                                 << "' does";
      if (o.default_value.empty()) continue;
      bool has_default = false;
      for (const std::string& row : rows)
        has_default |= row.find(o.default_value) != std::string::npos;
      EXPECT_TRUE(has_default) << "docs/cli.md section '" << where << "': no table row for "
                               << o.name << " gives its default '" << o.default_value << "'";
    }
  }
}

TEST(DocsCli, EveryDocumentedOptionExists) {
  static const std::regex opt("--[a-z][a-z-]*");
  for (const auto& [heading, text] : doc().sections) {
    const std::string sub = command_of(heading);
    if (sub.empty()) continue;
    std::set<std::string> known;
    for (const HelpOption& o : help_options(sub)) known.insert(o.name);
    for (const std::string& l : lines(text)) {
      if (l.rfind("| `--", 0) != 0) continue;
      const std::string first = l.substr(0, l.find('|', 1));
      for (std::sregex_iterator it(first.begin(), first.end(), opt), end; it != end; ++it)
        EXPECT_TRUE(known.count(it->str()))
            << "docs/cli.md documents " << it->str() << " for moro-cli " << sub
            << ", which its --help does not list";
    }
  }
}

TEST(DocsCli, EveryJsonKeyTheExamplesPrintIsDocumented) {
  std::set<std::string> with_json;
  for (const Ran& r : all_runs()) {
    const std::string sub = command_of(r.example.block->section);
    if (sub.empty() || r.example.command.find("--format=json") == std::string::npos ||
        r.run.exit_code != 0)
      continue;
    std::set<std::string> keys;
    for (const std::string& l : lines(r.run.out)) {
      const auto j = nlohmann::json::parse(l, nullptr, false);
      ASSERT_FALSE(j.is_discarded()) << r.example.command << ": not JSON: " << l;
      collect_keys(j, keys);
    }
    ASSERT_FALSE(keys.empty()) << r.example.command;
    with_json.insert(sub);
    const std::string& text = doc().sections.at(r.example.block->section);
    for (const std::string& k : keys)
      EXPECT_NE(text.find("`" + k + "`"), std::string::npos)
          << r.example.command << " prints the key \"" << k
          << "\", which its docs/cli.md section does not name";
  }
  for (const std::string& s : subcommands()) {
    // Only the commands with JSON output (convert writes robot files).
    if (std::any_of(help_options(s).begin(), help_options(s).end(),
                    [](const HelpOption& o) { return o.name == "--format"; })) {
      EXPECT_TRUE(with_json.count(s)) << "docs/cli.md has no --format=json example for " << s;
    }
  }
}

TEST(DocsCli, TerminalMessageIsWhatATerminalGets) {
  std::string shown;
  for (const Block& b : doc().blocks)
    for (const std::string& l : b.body)
      if (l.find("no configuration given") != std::string::npos) shown = l;
  ASSERT_FALSE(shown.empty()) << "docs/cli.md no longer shows the terminal-on-stdin message";
  const auto r = moro::test::run_cli_tty({"jacobian", moro::test::robot("planar_2r.yaml")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, shown + "\n");
}

TEST(DocsCli, LinksPointToExistingFilesAndHeadings) {
  std::ifstream in(MORO_SOURCE_DIR "/docs/cli.md");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  static const std::regex link("\\]\\(([a-z_.-]*\\.md|)(#[^)]*)?\\)");
  int checked = 0;
  for (std::sregex_iterator it(text.begin(), text.end(), link), end; it != end; ++it) {
    const std::string file = (*it)[1].str().empty() ? "cli.md" : (*it)[1].str();
    std::ifstream target(std::string(MORO_SOURCE_DIR "/docs/") + file);
    ASSERT_TRUE(target.good()) << "docs/cli.md links to docs/" << file << ", which does not exist";
    ++checked;
    if (!(*it)[2].matched) continue;
    std::set<std::string> anchors;
    for (std::string l; std::getline(target, l);)
      if (l.rfind('#', 0) == 0)
        anchors.insert(moro::test::anchor(l.substr(l.find_first_not_of('#') + 1)));
    EXPECT_TRUE(anchors.count((*it)[2].str().substr(1)))
        << "docs/cli.md links to " << file << (*it)[2].str() << ", a heading that does not exist";
  }
  EXPECT_GE(checked, 10);
}

}  // namespace

}  // namespace unity_test_docs_cli
