#include "yaml_tree.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>

namespace moro::yaml {

namespace {
const std::string kEmpty;
}  // namespace

Kind Node::kind() const {
  return doc_->nodes_[index_].kind;
}

const std::string& Node::scalar() const {
  return is_scalar() ? doc_->nodes_[index_].scalar : kEmpty;
}

YAML::Mark Node::mark() const {
  return doc_ ? doc_->nodes_[index_].mark : YAML::Mark::null_mark();
}

size_t Node::size() const {
  if (!doc_) return 0;
  const auto& e = doc_->nodes_[index_];
  return e.kind == Kind::Sequence ? e.count : e.kind == Kind::Map ? e.count / 2 : 0;
}

Node Node::item(size_t i) const {
  return Node(doc_, doc_->items_[doc_->nodes_[index_].first + i]);
}

Node Node::operator[](size_t i) const {
  if (is_scalar()) throw YAML::BadSubscript(mark(), i);
  return is_sequence() && i < size() ? item(i) : Node();
}

Node Node::operator[](const std::string& key) const {
  if (is_scalar()) throw YAML::BadSubscript(mark(), key);
  if (!is_map()) return Node();
  for (size_t i = 0, n = size(); i < n; ++i) {
    const Node k = item(2 * i);
    if (k.is_scalar() && k.scalar() == key) return item(2 * i + 1);
  }
  return Node();
}

Node Node::key(size_t i) const {
  return is_map() && i < size() ? item(2 * i) : Node();
}

Node Node::value(size_t i) const {
  return is_map() && i < size() ? item(2 * i + 1) : Node();
}

// Builds a Document from parser events as yaml-cpp's NodeBuilder builds YAML::Node: an anchor is
// registered when its node starts, so an alias (even one inside the anchored collection) is that
// node. A node is appended to its parent's children once complete; the children of every open
// collection wait on one stack and move to the arena, contiguous, when it closes.
class DocumentBuilder final : public YAML::EventHandler {
 public:
  explicit DocumentBuilder(Document& doc) : doc_(doc) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t anchor) override {
    complete(add(Kind::Null, m, anchor));
  }
  void OnAlias(const YAML::Mark&, YAML::anchor_t anchor) override {
    complete(anchors_.at(anchor));  // the parser rejects an unknown anchor before this
  }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t anchor,
                const std::string& value) override {
    const uint32_t i = add(Kind::Scalar, m, anchor);
    doc_.nodes_[i].scalar = value;
    complete(i);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(add(Kind::Sequence, m, anchor));
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(add(Kind::Map, m, anchor));
  }
  void OnMapEnd() override { close(); }

 private:
  uint32_t add(Kind kind, const YAML::Mark& m, YAML::anchor_t anchor) {
    const auto i = static_cast<uint32_t>(doc_.nodes_.size());
    doc_.nodes_.push_back({kind, m, {}});
    if (anchor) {
      if (anchor >= anchors_.size()) anchors_.resize(anchor + 1);
      anchors_[anchor] = i;
    }
    return i;
  }
  void complete(uint32_t i) {
    if (open_.empty()) {
      doc_.root_ = i;
      doc_.has_root_ = true;
    } else {
      pending_.push_back(i);
    }
  }
  void open(uint32_t i) { open_.push_back({i, pending_.size()}); }
  void close() {
    const Open o = open_.back();
    open_.pop_back();
    Document::Entry& e = doc_.nodes_[o.node];
    e.first = static_cast<uint32_t>(doc_.items_.size());
    e.count = static_cast<uint32_t>(pending_.size() - o.start);
    doc_.items_.insert(doc_.items_.end(), pending_.begin() + static_cast<std::ptrdiff_t>(o.start),
                       pending_.end());
    pending_.resize(o.start);
    complete(o.node);
  }

  struct Open {
    uint32_t node;
    size_t start;  // where its children begin in pending_
  };
  Document& doc_;
  std::vector<uint32_t> anchors_;
  std::vector<Open> open_;
  std::vector<uint32_t> pending_;
};

bool read_next_document(YAML::Parser& parser, Document& doc) {
  DocumentBuilder builder(doc);
  return parser.HandleNextDocument(builder);
}

}  // namespace moro::yaml
