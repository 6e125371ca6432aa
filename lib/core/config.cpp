#include "core/config.hpp"

#include <yaml-cpp/eventhandler.h>

#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <regex>
#include <sstream>

#include "core/input_file.hpp"

namespace graceloop::config {

namespace {

/// Reads the parser's events (not the loaded tree, so that aliases are never expanded) and
/// throws an InputError at the first mapping that has the same key twice (YAML 1.2 requires
/// keys to be unique, and yaml-cpp would keep both: the first wins on lookup, a merge takes
/// the last) or a key that is not a plain scalar (`? [a, b]: 1`), which no key reader names.
class DuplicateKeys : public YAML::EventHandler {
 public:
  explicit DuplicateKeys(std::string file) : file_(std::move(file)) {}
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { node(m, nullptr); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { node(m, nullptr); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t, const std::string& value) override {
    node(m, &value);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(m, nullptr);
    frames_.push_back({false, true, {}});
  }
  void OnSequenceEnd() override { frames_.pop_back(); }
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(m, nullptr);
    frames_.push_back({true, true, {}});
  }
  void OnMapEnd() override { frames_.pop_back(); }

 private:
  struct Frame {
    bool map;
    bool expect_key;
    std::map<std::string, int> keys;  // key -> 1-based line
  };
  void node(const YAML::Mark& m, const std::string* scalar) {
    if (frames_.empty() || !frames_.back().map) return;
    Frame& f = frames_.back();
    if (f.expect_key && !scalar)
      throw InputError({file_, m.line + 1}, "a key must be a plain name (a scalar), not a list, mapping, null or alias");
    if (f.expect_key) {
      auto [it, fresh] = f.keys.emplace(*scalar, m.line + 1);
      if (!fresh)
        throw InputError({file_, m.line + 1, *scalar}, "duplicate key '" + *scalar + "' (first at line " +
                                                         std::to_string(it->second) + "): each key may appear once");
    }
    f.expect_key = !f.expect_key;
  }
  std::string file_;
  std::vector<Frame> frames_;
};

void reject_duplicate_keys(const std::string& text, const std::string& name) {
  std::stringstream in(text);
  YAML::Parser parser(in);
  DuplicateKeys handler(name);
  parser.HandleNextDocument(handler);  // the first document, the one YAML::Load reads
}

}  // namespace

std::optional<std::string> positive(const double& v) {
  if (std::isinf(v)) return "is not finite: expected a finite number > 0";
  if (!(v > 0)) return "must be > 0";
  return std::nullopt;
}
std::optional<std::string> non_negative(const double& v) {
  if (std::isinf(v)) return "is not finite: expected a finite number >= 0";
  if (!(v >= 0)) return "must be >= 0";
  return std::nullopt;
}
std::optional<std::string> positive_int(const int& v) {
  if (v <= 0) return "must be a positive integer";
  return std::nullopt;
}
std::optional<std::string> non_negative_int(const int& v) {
  if (v < 0) return "must be >= 0";
  return std::nullopt;
}
Check<std::string> one_of(std::vector<std::string> choices) {
  return [choices](const std::string& v) -> std::optional<std::string> {
    for (const auto& c : choices)
      if (c == v) return std::nullopt;
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
    return "is not one of: " + list;
  };
}
std::optional<std::string> plain_name(const std::string& v) {
  static const std::regex name("[A-Za-z0-9_+][A-Za-z0-9._+-]{0,99}");
  if (std::regex_match(v, name)) return std::nullopt;
  return "is not a plain name: expected 1 to 100 characters of A-Z a-z 0-9 . _ + -, not starting with '.' or '-' "
         "(no path separators, spaces or control characters)";
}
Check<std::string> matches(const std::string& regex, std::string expected) {
  const auto pattern = std::make_shared<const std::regex>(regex);
  return [pattern, expected](const std::string& v) -> std::optional<std::string> {
    if (std::regex_match(v, *pattern)) return std::nullopt;
    return "is not accepted: expected " + expected;
  };
}

Check<double> within(double lo, double hi, const std::string& why) {
  std::ostringstream range;  // six significant digits: 0.1..60, not the emitter's 17
  range << lo << ".." << hi;
  return [text = range.str(), lo, hi, why](const double& v) -> std::optional<std::string> {
    if (v >= lo && v <= hi) return std::nullopt;
    return "must be within " + text + " (" + why + ")";
  };
}
Check<int> int_within(int lo, int hi, const std::string& why) {
  return [lo, hi, why](const int& v) -> std::optional<std::string> {
    if (v >= lo && v <= hi) return std::nullopt;
    return "must be within " + std::to_string(lo) + ".." + std::to_string(hi) + " (" + why + ")";
  };
}

std::string flow_text(const YAML::Node& node) {
  YAML::Emitter e;
  e << YAML::Flow << node;
  return e.good() ? std::string(e.c_str()) : std::string("?");
}

template <> std::string type_name<double>() { return "number"; }
template <> std::string type_name<int>() { return "integer"; }
template <> std::string type_name<long>() { return "integer"; }
template <> std::string type_name<bool>() { return "boolean"; }
template <> std::string type_name<std::string>() { return "string"; }
template <> std::string type_name<std::vector<double>>() { return "list of numbers"; }
template <> std::string type_name<std::vector<int>>() { return "list of integers"; }
template <> std::string type_name<std::vector<std::string>>() { return "list of strings"; }
template <> std::string type_name<std::vector<std::vector<double>>>() { return "list of lists of numbers"; }

Node::Node(YAML::Node node, std::shared_ptr<State> state, std::string path, YAML::Node resolved)
    : node_(std::move(node)), state_(std::move(state)), path_(std::move(path)), resolved_(std::move(resolved)) {}

Node Node::load_file(const std::string& path) {
  require_regular_input(path, "a YAML config file", input_limit::config);
  std::ifstream in(path);
  if (!in) throw InputError({path}, "cannot open the config file");
  std::stringstream ss;
  ss << in.rdbuf();
  return from_string(ss.str(), path);
}

Node Node::from_yaml(const YAML::Node& tree, const std::string& name) {
  YAML::Emitter e;
  e << tree;
  return from_string(e.c_str(), name);
}

Node Node::from_string(const std::string& text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError({name, e.mark.line + 1}, "YAML syntax error: " + e.msg);
  }
  reject_duplicate_keys(text, name);
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw InputError({name, root.Mark().line + 1}, "expected a mapping of keys at the top level");
  auto state = std::make_shared<State>();
  state->file = name;
  state->resolved = YAML::Node(YAML::NodeType::Map);
  return Node(root, state, "", state->resolved);
}

Node Node::documentation(std::vector<KeyDoc>* sink) {
  auto state = std::make_shared<State>();
  state->file = "<documentation>";
  state->docs = sink;
  state->resolved = YAML::Node(YAML::NodeType::Map);
  return Node(YAML::Node(YAML::NodeType::Map), state, "", state->resolved);
}

void Node::declare(const std::string& key, const std::string& type, const std::string& unit,
                   const std::string& default_text, const std::string& description, bool required) const {
  used_->insert(key);
  if (state_->docs) state_->docs->push_back({full(key), type, unit, default_text, description, required});
}

bool Node::has(const std::string& key) const { return !documenting() && node_[key]; }

Node Node::child(const std::string& key, const std::string& description) const {
  declare(key, "mapping", "", "", description, true);
  if (documenting()) return Node(node_, state_, full(key), resolved_[key] = YAML::Node(YAML::NodeType::Map));
  if (!node_[key]) fail(key, "required section is missing (" + description + ")");
  if (!node_[key].IsMap()) fail(key, "expected a mapping of keys");
  return Node(node_[key], state_, full(key), resolved_[key] = YAML::Node(YAML::NodeType::Map));
}

Node Node::child_or_empty(const std::string& key, const std::string& description) const {
  declare(key, "mapping", "", "{}", description, false);
  YAML::Node res = resolved_[key] = YAML::Node(YAML::NodeType::Map);
  if (documenting() || !node_[key] || node_[key].IsNull())
    return Node(YAML::Node(YAML::NodeType::Map), state_, full(key), res);
  if (!node_[key].IsMap()) fail(key, "expected a mapping of keys");
  return Node(node_[key], state_, full(key), res);
}

std::vector<Node> Node::sequence(const std::string& key, const std::string& description) const {
  declare(key, "list of mappings", "", "", description, true);
  std::vector<Node> out;
  YAML::Node res = resolved_[key] = YAML::Node(YAML::NodeType::Sequence);
  if (documenting()) {
    YAML::Node r(YAML::NodeType::Map);
    out.push_back(Node(YAML::Node(YAML::NodeType::Map), state_, full(key) + "[]", r));
    return out;
  }
  if (!node_[key]) fail(key, "required list is missing (" + description + ")");
  if (!node_[key].IsSequence()) fail(key, "expected a list");
  std::size_t i = 0;
  for (const auto& item : node_[key]) {
    if (!item.IsMap()) fail(key, "item " + std::to_string(i) + " is not a mapping");
    YAML::Node r(YAML::NodeType::Map);
    res.push_back(r);
    out.push_back(Node(item, state_, full(key) + "[" + std::to_string(i) + "]", res[i]));
    ++i;
  }
  return out;
}

InputLocation Node::location(const std::string& key) const {
  int line = 0;
  if (!documenting()) {
    if (node_[key]) line = node_[key].Mark().line + 1;
    else line = node_.Mark().line + 1;
  }
  return {state_->file, line > 0 ? line : 0, full(key)};
}

void Node::fail(const std::string& key, const std::string& problem) const {
  throw InputError(location(key), problem);
}

void Node::finish() const {
  if (documenting()) return;
  for (const auto& kv : node_) {
    auto key = kv.first.as<std::string>();
    if (!used_->count(key)) {
      std::string known;
      for (const auto& k : *used_) known += (known.empty() ? "" : ", ") + k;
      throw InputError({state_->file, kv.first.Mark().line + 1, full(key)},
                       "unknown key (known keys here: " + (known.empty() ? std::string("none") : known) + ")");
    }
  }
}

std::string Node::resolved_yaml() const {
  YAML::Emitter out;
  out << state_->resolved;
  return out.c_str();
}

std::string markdown(const std::vector<KeyDoc>& keys) {
  std::string s = "| key | type | unit | default | description |\n|---|---|---|---|---|\n";
  for (const auto& k : keys) {
    std::string def = k.required ? "(required)" : k.default_value;
    for (auto& c : def)
      if (c == '\n') c = ' ';
    s += "| `" + k.path + "` | " + k.type + " | " + k.unit + " | " + def + " | " + k.description + " |\n";
  }
  return s;
}

}  // namespace graceloop::config

namespace graceloop::config {

namespace {
std::vector<Schema>& schema_registry() {
  static std::vector<Schema> r;
  return r;
}
}  // namespace

void register_schema(Schema schema) { schema_registry().push_back(std::move(schema)); }
const std::vector<Schema>& schemas() { return schema_registry(); }

std::vector<KeyDoc> document(const Schema& schema) {
  std::vector<KeyDoc> keys;
  schema.read(Node::documentation(&keys));
  return keys;
}

}  // namespace graceloop::config
