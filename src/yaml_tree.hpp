// A read-only YAML document tree built from one document of yaml-cpp's event stream. The robot
// file is parsed once: the same parser pass that checks the file holds a single document builds
// the tree the loader reads (YAML::Load would parse the text again, and yaml-cpp's NodeBuilder,
// which builds YAML::Node from events, is not part of its installed API).
#pragma once

#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

namespace moro::yaml {

enum class Kind : unsigned char { Null, Scalar, Sequence, Map };

class Document;
class PairIterator;

// A node of a Document, or absent (what a lookup that finds nothing returns; false in a
// condition). An alias is the node it names: the same node, with the mark of its anchor, as in
// yaml-cpp. Valid while its Document lives.
class Node {
 public:
  Node() = default;

  explicit operator bool() const { return doc_ != nullptr; }
  bool is_null() const { return doc_ && kind() == Kind::Null; }
  bool is_scalar() const { return doc_ && kind() == Kind::Scalar; }
  bool is_sequence() const { return doc_ && kind() == Kind::Sequence; }
  bool is_map() const { return doc_ && kind() == Kind::Map; }
  // Whether both are the same node of one document (an alias and its anchor are).
  bool is(const Node& other) const { return doc_ == other.doc_ && index_ == other.index_; }

  // The text of a scalar, as yaml-cpp's Scalar() gives it; empty for any other node.
  const std::string& scalar() const;
  // Where the node starts (0-based line, column and byte offset), the mark yaml-cpp's node would
  // carry; the null mark for an absent node.
  YAML::Mark mark() const;
  // Items of a sequence, key-value pairs of a map, 0 for anything else.
  size_t size() const;

  // Item i of a sequence; absent past its end and for a null or a map (the loader never indexes a
  // map by number). Throws YAML::BadSubscript on a scalar, as yaml-cpp's const operator[] does.
  Node operator[](size_t i) const;
  // The value of a map's first pair whose key is a scalar equal to `key` (tag and quoting
  // ignored, as in yaml-cpp); absent if none, and for a null or a sequence. Throws
  // YAML::BadSubscript on a scalar, as yaml-cpp's const operator[] does.
  Node operator[](const std::string& key) const;

  // Pair i of a map, in document order (repeated keys included, as yaml-cpp keeps them).
  Node key(size_t i) const;
  Node value(size_t i) const;

  // A map's pairs in document order; nothing for any other node.
  PairIterator begin() const;
  PairIterator end() const;

 private:
  friend class Document;
  Node(const Document* doc, uint32_t index) : doc_(doc), index_(index) {}
  Kind kind() const;
  Node item(size_t i) const;

  const Document* doc_ = nullptr;
  uint32_t index_ = 0;
};

// A key-value pair of a map.
struct Pair {
  Node first, second;
};

// Walks a map's pairs in document order.
class PairIterator {
 public:
  using iterator_category = std::forward_iterator_tag;
  using value_type = Pair;
  using difference_type = std::ptrdiff_t;
  using pointer = const Pair*;
  using reference = Pair;
  PairIterator(const Node& map, size_t i) : map_(map), i_(i) {}
  Pair operator*() const { return {map_.key(i_), map_.value(i_)}; }
  PairIterator& operator++() {
    ++i_;
    return *this;
  }
  bool operator!=(const PairIterator& o) const { return i_ != o.i_; }
  bool operator==(const PairIterator& o) const { return i_ == o.i_; }

 private:
  Node map_;
  size_t i_;
};

inline PairIterator Node::begin() const {
  return {*this, 0};
}
inline PairIterator Node::end() const {
  return {*this, is_map() ? size() : 0};
}

// The nodes of one YAML document in an arena: each collection's children are stored
// contiguously (a map's as key, value, key, value, ...). Nodes point into their Document: take
// them once it has its place (a move leaves earlier handles pointing at the moved-from object).
class Document {
 public:
  Document() = default;
  // A moved-from Document is empty (no root), not one whose root points past its nodes.
  Document(Document&& other) noexcept { *this = std::move(other); }
  Document& operator=(Document&& other) noexcept {
    nodes_ = std::move(other.nodes_);
    items_ = std::move(other.items_);
    root_ = other.root_;
    has_root_ = std::exchange(other.has_root_, false);
    other.nodes_.clear();
    other.items_.clear();
    return *this;
  }
  Document(const Document&) = delete;
  Document& operator=(const Document&) = delete;

  // The document's root node; absent if no document was read.
  Node root() const { return has_root_ ? Node(this, root_) : Node(); }

 private:
  friend class Node;
  friend class DocumentBuilder;
  struct Entry {
    Kind kind;
    YAML::Mark mark;
    std::string scalar;
    uint32_t first = 0, count = 0;  // children: items_[first, first + count)
  };
  std::vector<Entry> nodes_;
  std::vector<uint32_t> items_;
  uint32_t root_ = 0;
  bool has_root_ = false;
};

// Reads the next document of `parser` into `doc` (which must be empty): true if there was one,
// false at the end of the stream. Throws what YAML::Parser::HandleNextDocument throws
// (YAML::ParserException, YAML::DeepRecursion).
bool read_next_document(YAML::Parser& parser, Document& doc);

}  // namespace moro::yaml
