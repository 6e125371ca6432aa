// Config reading with declared keys (GROOPS style): every key a reader asks for is declared
// right there, once, with its unit, default and description. The same reader run in
// documentation mode lists the keys for --help and docs/, and keys that no reader asked for
// are errors naming the file and line. The values read (defaults included) form the
// "resolved config" whose hash identifies a stage's output.
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace graceloop::config {

/// One declared key, as the documentation shows it.
struct KeyDoc {
  std::string path;           ///< dotted path, e.g. "forces.drag.c_d"
  std::string type;           ///< "number", "integer", "string", ...
  std::string unit;           ///< SI unit or "1" for dimensionless, "" for none
  std::string default_value;  ///< YAML text of the default; empty when required
  std::string description;
  bool required = false;
};

/// A check on a value: returns the problem ("must be > 0") or nothing.
template <class T>
using Check = std::function<std::optional<std::string>(const T&)>;

/// Finite and > 0 (NaN and infinities are refused: `.inf` is valid YAML for a number).
std::optional<std::string> positive(const double& v);
/// Finite and >= 0.
std::optional<std::string> non_negative(const double& v);
std::optional<std::string> positive_int(const int& v);
std::optional<std::string> non_negative_int(const int& v);
/// A check that the string is one of the choices.
Check<std::string> one_of(std::vector<std::string> choices);
/// A name that becomes part of a path, a job name or a script line: 1 to 100 characters of
/// A-Z a-z 0-9 . _ + -, not starting with '.' or '-' (so never "..", a hidden file or an
/// option): an output named by it stays inside the folder it is written into.
std::optional<std::string> plain_name(const std::string& v);
/// A check that the whole string matches `regex` (ECMAScript); `expected` says in words what
/// is accepted ("a Slurm partition name: A-Z a-z 0-9 . _ - and commas").
Check<std::string> matches(const std::string& regex, std::string expected);
/// A check that lo <= v <= hi (NaN fails); `why` says where the bounds come from.
Check<double> within(double lo, double hi, const std::string& why);
Check<int> int_within(int lo, int hi, const std::string& why);

/// A YAML mapping being read.
class Node {
 public:
  /// Parses a file; a YAML syntax error is an InputError with its line.
  static Node load_file(const std::string& path);
  static Node from_string(const std::string& text, const std::string& name);
  /// A node of an edited or merged YAML tree, named `name` in messages (line numbers refer
  /// to the tree's emitted text).
  static Node from_yaml(const YAML::Node& tree, const std::string& name);
  /// A node in documentation mode: readers record their keys into `sink` and get defaults.
  static Node documentation(std::vector<KeyDoc>* sink);

  template <class T>
  T get(const std::string& key, const T& default_value, const std::string& unit,
        const std::string& description, const Check<T>& check = {}) const;
  template <class T>
  T require(const std::string& key, const std::string& unit, const std::string& description,
            const Check<T>& check = {}) const;

  /// A nested mapping that must be present.
  Node child(const std::string& key, const std::string& description) const;
  /// A nested mapping that may be absent (then every key in it takes its default).
  Node child_or_empty(const std::string& key, const std::string& description) const;
  /// A sequence of mappings.
  std::vector<Node> sequence(const std::string& key, const std::string& description) const;
  bool has(const std::string& key) const;

  /// Throws an InputError for the first key of this mapping that no reader asked for.
  void finish() const;
  /// Throws an InputError for this key with the given problem.
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;
  InputLocation location(const std::string& key) const;

  const std::string& file() const { return state_->file; }
  const std::string& path() const { return path_; }
  bool documenting() const { return state_->docs != nullptr; }
  /// The values read so far with defaults filled in, as YAML text (key order as read).
  std::string resolved_yaml() const;
  /// The raw YAML (for values that need their own parsing).
  const YAML::Node& yaml() const { return node_; }

 private:
  struct State {
    std::string file;
    std::vector<KeyDoc>* docs = nullptr;
    YAML::Node resolved;
  };
  Node(YAML::Node node, std::shared_ptr<State> state, std::string path, YAML::Node resolved);
  std::string full(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  void declare(const std::string& key, const std::string& type, const std::string& unit,
               const std::string& default_text, const std::string& description, bool required) const;
  template <class T>
  T convert(const std::string& key, const YAML::Node& value) const;

  YAML::Node node_;
  std::shared_ptr<State> state_;
  std::string path_;
  mutable YAML::Node resolved_;  // this mapping's part of state_->resolved (a YAML handle)
  std::shared_ptr<std::set<std::string>> used_ = std::make_shared<std::set<std::string>>();
};

/// One-line YAML text of a node (flow style), for messages and documentation.
std::string flow_text(const YAML::Node& node);

/// Type names for the documentation.
template <class T> std::string type_name();

/// Markdown table of declared keys (for docs/ and --help).
std::string markdown(const std::vector<KeyDoc>& keys);

// ---- template implementation ----

template <class T>
T Node::convert(const std::string& key, const YAML::Node& value) const {
  try {
    return value.as<T>();
  } catch (const YAML::Exception&) {
    std::string text;
    text = flow_text(value);
    fail(key, "value '" + text + "' is not a valid " + type_name<T>());
  }
}

template <class T>
T Node::get(const std::string& key, const T& default_value, const std::string& unit,
            const std::string& description, const Check<T>& check) const {
  YAML::Node d;
  d = default_value;
  declare(key, type_name<T>(), unit, flow_text(d), description, false);
  if (documenting() || !node_[key]) {
    resolved_[key] = default_value;
    return default_value;
  }
  T v = convert<T>(key, node_[key]);
  if (check)
    if (auto problem = check(v)) fail(key, "value " + flow_text(node_[key]) + " " + *problem);
  resolved_[key] = v;
  return v;
}

template <class T>
T Node::require(const std::string& key, const std::string& unit, const std::string& description,
                const Check<T>& check) const {
  declare(key, type_name<T>(), unit, "", description, true);
  if (documenting()) return T{};
  if (!node_[key]) fail(key, "required key is missing (" + description + ")");
  T v = convert<T>(key, node_[key]);
  if (check)
    if (auto problem = check(v)) fail(key, "value " + flow_text(node_[key]) + " " + *problem);
  resolved_[key] = v;
  return v;
}

}  // namespace graceloop::config

namespace graceloop::config {

/// A kind of config file (a shape, an instrument, a scenario section...) whose reader can run
/// in documentation mode; `graceloop config-doc` prints every registered kind's keys.
struct Schema {
  std::string name;         ///< e.g. "shape"
  std::string description;  ///< one line
  std::function<void(const Node&)> read;  ///< reads (and validates) a node of this kind
};

/// Registers a schema (call from a static object in the reader's .cpp, or at start-up).
void register_schema(Schema schema);
const std::vector<Schema>& schemas();
/// The keys a schema's reader declares, from a documentation-mode run.
std::vector<KeyDoc> document(const Schema& schema);

}  // namespace graceloop::config
