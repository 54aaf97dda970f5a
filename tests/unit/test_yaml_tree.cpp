// The robot file's YAML tree (src/yaml_tree.hpp) against yaml-cpp's own YAML::Load of the same
// text, the independent oracle: node types, marks, scalars, sizes, pair order, lookups, alias
// identity and lookup errors, on the robots/ files and on inputs chosen for YAML's corners.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "../src/yaml_tree.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_yaml_tree {

namespace {
namespace fs = std::filesystem;
using moro::yaml::Document;
using moro::yaml::Node;

YAML::NodeType::value type_of(const Node& n) {
  if (n.is_null()) return YAML::NodeType::Null;
  if (n.is_scalar()) return YAML::NodeType::Scalar;
  if (n.is_sequence()) return YAML::NodeType::Sequence;
  if (n.is_map()) return YAML::NodeType::Map;
  return YAML::NodeType::Undefined;
}

// What a lookup throws: "" if nothing, else the message and where.
template <typename F>
std::string thrown(F f) {
  try {
    f();
  } catch (const YAML::BadSubscript& e) {
    return e.msg + " at " + std::to_string(e.mark.line) + ":" + std::to_string(e.mark.column);
  }
  return "";
}

// Walks the tree and yaml-cpp's node side by side, recording every pair of nodes it meets so that
// aliases can be checked to share a node in both.
class Compare {
 public:
  void node(const Node& t, const YAML::Node& y, const std::string& path, int depth = 0) {
    SCOPED_TRACE(path);
    ASSERT_TRUE(t);
    ASSERT_TRUE(y.IsDefined());
    seen_.emplace_back(t, y);
    EXPECT_EQ(type_of(t), y.Type());
    EXPECT_EQ(t.mark().line, y.Mark().line);
    EXPECT_EQ(t.mark().column, y.Mark().column);
    EXPECT_EQ(t.mark().pos, y.Mark().pos);
    EXPECT_EQ(t.scalar(), y.Scalar());
    EXPECT_EQ(t.size(), y.size());
    lookups(t, y);
    if (depth == kMaxDepth) return;  // an alias inside its own anchor makes the graph cyclic
    if (y.IsSequence()) {
      for (size_t i = 0; i < y.size(); ++i)
        node(t[i], y[i], path + "[" + std::to_string(i) + "]", depth + 1);
    } else if (y.IsMap()) {
      size_t i = 0;
      for (auto it = y.begin(); it != y.end(); ++it, ++i) {
        const std::string at = path + "{" + std::to_string(i) + "}";
        node(t.key(i), it->first, at + ".key", depth + 1);
        node(t.value(i), it->second, at + ".value", depth + 1);
      }
      EXPECT_EQ(i, t.size());
      size_t pairs = 0;
      for (const auto& kv : t) {
        EXPECT_TRUE(kv.first.is(t.key(pairs)));
        EXPECT_TRUE(kv.second.is(t.value(pairs)));
        ++pairs;
      }
      EXPECT_EQ(pairs, t.size());
    }
  }

  // Two nodes are one node in the tree exactly when they are in yaml-cpp.
  void identities() const {
    for (size_t i = 0; i < seen_.size(); ++i)
      for (size_t j = i + 1; j < seen_.size(); ++j)
        EXPECT_EQ(seen_[i].first.is(seen_[j].first), seen_[i].second.is(seen_[j].second))
            << "nodes " << i << " and " << j;
  }

 private:
  static constexpr int kMaxDepth = 8;

  // const operator[] of yaml-cpp: by every scalar key present, by a missing key, by index.
  static void lookups(const Node& t, const YAML::Node& y) {
    std::vector<std::string> keys = {"no such key", "", "~", "null", "0"};
    if (y.IsMap())
      for (auto it = y.begin(); it != y.end(); ++it)
        if (it->first.IsScalar()) keys.push_back(it->first.Scalar());
    for (const std::string& k : keys) {
      SCOPED_TRACE("key '" + k + "'");
      const std::string t_err = thrown([&] { (void)t[k]; });
      EXPECT_EQ(t_err, thrown([&] { (void)y[k]; }));
      if (!t_err.empty()) continue;
      const Node tv = t[k];
      const YAML::Node yv = y[k];
      ASSERT_EQ(static_cast<bool>(tv), yv.IsDefined());
      if (!tv) continue;
      EXPECT_EQ(type_of(tv), yv.Type());
      EXPECT_EQ(tv.mark().pos, yv.Mark().pos);
      EXPECT_EQ(tv.scalar(), yv.Scalar());
    }
    if (y.IsMap()) return;  // yaml-cpp reads a number as a key there; the tree does not
    for (size_t i : {size_t{0}, y.size(), y.size() + 1}) {
      SCOPED_TRACE("index " + std::to_string(i));
      const std::string t_err = thrown([&] { (void)t[i]; });
      EXPECT_EQ(t_err, thrown([&] { (void)y[i]; }));
      if (t_err.empty()) {
        EXPECT_EQ(static_cast<bool>(t[i]), y[i].IsDefined());
      }
    }
  }

  std::vector<std::pair<Node, YAML::Node>> seen_;
};

void expect_same_as_yaml_cpp(const std::string& text) {
  SCOPED_TRACE(text);
  std::istringstream in(text);
  YAML::Parser parser(in);
  Document doc;
  ASSERT_TRUE(moro::yaml::read_next_document(parser, doc));
  const YAML::Node oracle = YAML::Load(text);
  Compare c;
  c.node(doc.root(), oracle, "root");
  if (text.find('*') != std::string::npos) c.identities();  // n^2 pairs: only where aliases are
}

TEST(YamlTree, RobotFilesAsYamlCppReadsThem) {
  int files = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(MORO_SOURCE_DIR) / "robots")) {
    if (entry.path().extension() != ".yaml") continue;
    std::ifstream f(entry.path());
    std::stringstream text;
    text << f.rdbuf();
    expect_same_as_yaml_cpp(text.str());
    ++files;
  }
  EXPECT_GE(files, 10);
}

TEST(YamlTree, CornersAsYamlCppReadsThem) {
  for (const char* text : {
           // anchors and aliases: as values, in lists, as a key, a repeated alias
           "a: &x {b: 1, c: [2, 3]}\nd: *x\ne: [*x, &y 4, *y]\nf: *y\n",
           "base: &b 1\n*b : 2\nk: *b\n",
           // an alias inside its own anchor: the collection contains itself
           "&r [*r, 1]\n",
           "&m {self: *m, n: 1}\n",
           // repeated keys: both kept, the first found
           "a: 1\na: 2\nb: {x: 1, x: 2}\n",
           // quoted keys and values, a tagged key
           "'a': 1\n\"b\": 2\nc: 'x'\n!!str d: 3\n",
           // null values: empty, ~, null, tagged; a null key
           "a:\nb: ~\nc: null\nd: !!null\ne: ''\n~: 5\nf:\n",
           // empty flow collections
           "a: []\nb: {}\nc: [[], {}]\n",
           // complex keys
           "? [1, 2]\n: x\n? {a: 1}\n: y\nz: 1\n",
           // flow inside block, block scalars, tags on collections
           "joints:\n  - {type: r, a: [1, {b: 2}]}\n  - [1, 2, 3]\n  - - x\n    - y\n",
           "a: |\n  x\n  y\nb: >\n  p\n  q\nc: !foo [1]\nd: !!map {e: 1}\n",
           // a merge key is an ordinary key to yaml-cpp 0.7
           "x: &x {a: 1}\ny:\n  <<: *x\n  b: 2\n",
           // roots other than a map
           "[1, [2, {a: 3}]]\n",
           "just text\n",
           "~\n",
           "--- &a\n- 1\n",
       })
    expect_same_as_yaml_cpp(text);
}

// Only the first document is read: the next call reads the second, then the end of the stream.
TEST(YamlTree, OneDocumentPerCall) {
  std::istringstream in("a: 1\n---\n[b]\n");
  YAML::Parser parser(in);
  Document first, second, third;
  ASSERT_TRUE(moro::yaml::read_next_document(parser, first));
  ASSERT_TRUE(moro::yaml::read_next_document(parser, second));
  EXPECT_FALSE(moro::yaml::read_next_document(parser, third));
  EXPECT_EQ(first.root()["a"].scalar(), "1");
  EXPECT_EQ(first.root().size(), 1u);
  ASSERT_TRUE(second.root().is_sequence());
  EXPECT_EQ(second.root()[0].scalar(), "b");
  EXPECT_EQ(second.root().mark().line, 2);
  EXPECT_FALSE(third.root());
}

}  // namespace

}  // namespace unity_test_yaml_tree
