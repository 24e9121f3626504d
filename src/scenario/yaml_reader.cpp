#include "scenario/yaml_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "input_file.hpp"

namespace iceplan {
namespace {

bool is_name_character(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '.' || c == '-';
}

std::string_view without_plus(std::string_view text) {
  return !text.empty() && text[0] == '+' ? text.substr(1) : text;
}

bool is_core_int(std::string_view text) {
  if (!text.empty() && (text[0] == '+' || text[0] == '-')) text.remove_prefix(1);
  return !text.empty() && std::all_of(text.begin(), text.end(), is_digit);
}

// [-+]? ( \. [0-9]+ | [0-9]+ ( \. [0-9]* )? ) ( [eE] [-+]? [0-9]+ )?
bool is_core_float(std::string_view text) {
  if (!text.empty() && (text[0] == '+' || text[0] == '-')) text.remove_prefix(1);
  std::size_t i = 0;
  std::size_t mantissa_digits = 0;
  while (i < text.size() && is_digit(text[i])) ++i, ++mantissa_digits;
  if (i < text.size() && text[i] == '.') {
    ++i;
    while (i < text.size() && is_digit(text[i])) ++i, ++mantissa_digits;
  }
  if (mantissa_digits == 0) return false;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    std::size_t exponent_digits = 0;
    while (i < text.size() && is_digit(text[i])) ++i, ++exponent_digits;
    if (exponent_digits == 0) return false;
  }
  return i == text.size();
}

std::optional<double> special_float(std::string_view text) {
  if (text == ".nan" || text == ".NaN" || text == ".NAN") {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const double sign = !text.empty() && text[0] == '-' ? -1.0 : 1.0;
  if (!text.empty() && (text[0] == '+' || text[0] == '-')) text.remove_prefix(1);
  if (text == ".inf" || text == ".Inf" || text == ".INF") return sign * kInf;
  return std::nullopt;
}

std::string map_description(std::span<const std::string_view> allowed) {
  return "a map with keys " + join(allowed, ", ");
}

}  // namespace

std::string join_path(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::string index_path(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

FilePosition position_of(const YAML::Mark& mark) {
  return {mark.line >= 0 ? mark.line + 1 : 0, mark.column >= 0 ? mark.column + 1 : 0};
}

std::string read_input_file(const std::string& path) {
  FileText file = read_regular_file(path, kMaxYamlFileBytes);
  if (!file.ok()) throw ScenarioError(path, 0, 0, "", file.problem);
  return std::move(file.text);
}

namespace {

std::string too_deep() {
  return "nested more than " + std::to_string(kMaxYamlDepth) + " levels deep; expected at most " +
         std::to_string(kMaxYamlDepth);
}

// Walks the tree as a reader would, aliases expanded, until a bound is passed.
class BoundsWalk {
 public:
  explicit BoundsWalk(const std::string& origin) : origin_(origin) {}

  void visit(const YAML::Node& node, int depth) {
    if (depth > kMaxYamlDepth) {
      fail(node, too_deep());
    }
    if (++nodes_ > kMaxYamlNodes) {
      fail(node, "expected at most " + std::to_string(kMaxYamlNodes) +
                     " values with every alias expanded (aliases that repeat aliases multiply)");
    }
    if (node.IsSequence()) {
      for (const YAML::Node& item : node) visit(item, depth + 1);
    } else if (node.IsMap()) {
      for (auto it = node.begin(); it != node.end(); ++it) {
        visit(it->first, depth + 1);
        visit(it->second, depth + 1);
      }
    }
  }

 private:
  [[noreturn]] void fail(const YAML::Node& node, const std::string& expected) const {
    const FilePosition at = position_of(node.Mark());
    throw ScenarioError(origin_, at.line, at.column, "", expected);
  }

  const std::string& origin_;
  std::size_t nodes_ = 0;
};

}  // namespace

YAML::Node load_bounded(const std::string& text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::DeepRecursion& error) {  // yaml-cpp's own guard, deeper than ours
    throw ScenarioError(origin, error.mark.line + 1, error.mark.column + 1, "", too_deep());
  }
  BoundsWalk(origin).visit(root, 1);
  return root;
}

YAML::Node parse_document(const std::string& text, const std::string& origin) {
  try {
    return load_bounded(text, origin);
  } catch (const YAML::ParserException& error) {
    throw ScenarioError(origin, error.mark.line + 1, error.mark.column + 1, "",
                        "invalid YAML: " + error.msg);
  }
}

ScalarValue classify(const YAML::Node& node) {
  ScalarValue value;
  if (node.IsNull()) {
    value.kind = ScalarKind::kNull;
    return value;
  }
  // Quoted ("!") or explicitly tagged scalars are strings as written.
  if (!node.IsScalar() || node.Tag() != "?") return value;
  const std::string& text = node.Scalar();
  if (text == "true" || text == "True" || text == "TRUE" || text == "false" || text == "False" ||
      text == "FALSE") {
    value.kind = ScalarKind::kBool;
    value.boolean = text[0] == 't' || text[0] == 'T';
    return value;
  }
  if (is_core_int(text)) {
    const std::string_view digits = without_plus(text);
    const auto result =
        std::from_chars(digits.data(), digits.data() + digits.size(), value.integer);
    if (result.ec == std::errc()) {
      value.kind = ScalarKind::kInt;
      value.number = static_cast<double>(value.integer);
      return value;
    }
    // Too large for long long: still a number, resolved as a float below.
  }
  if (is_core_float(text)) {
    const std::string_view digits = without_plus(text);
    const auto result = std::from_chars(digits.data(), digits.data() + digits.size(), value.number);
    if (result.ec == std::errc::result_out_of_range) {
      // from_chars leaves the value unset: decide between overflow and underflow.
      const std::size_t e = text.find_first_of("eE");
      const bool underflow = e != std::string::npos && e + 1 < text.size() && text[e + 1] == '-';
      value.number = underflow ? 0.0 : (text[0] == '-' ? -kInf : kInf);
    }
    value.kind = ScalarKind::kFloat;
    return value;
  }
  if (const std::optional<double> special = special_float(text)) {
    value.kind = ScalarKind::kFloat;
    value.number = *special;
  }
  return value;
}

bool Provenance::from_override(std::string_view path) const {
  for (std::size_t i = 1; i <= path.size(); ++i) {
    if (i == path.size() || path[i] == '.' || path[i] == '[') {
      if (overridden_.count(path.substr(0, i)) > 0) return true;
    }
  }
  return false;
}

void Provenance::fail(const std::string& path, const YAML::Mark& mark, const std::string& message,
                      ScenarioError::Kind kind) const {
  if (from_override(path)) throw ScenarioError(kOverrideSource, 0, 0, path, message, kind);
  const FilePosition position = position_of(mark);
  throw ScenarioError(file_, position.line, position.column, path, message, kind);
}

Value::Value(const Provenance& provenance, YAML::Node node, std::string path, YAML::Mark key_mark)
    : provenance_(&provenance),
      node_(std::move(node)),
      path_(std::move(path)),
      key_mark_(key_mark),
      present_(true) {
  // A null value (`key:`) has the mark of whatever follows it; the key's mark is better.
  const YAML::Mark own = node_.Mark();
  mark_ = !node_.IsNull() && own.line >= 0 ? own : key_mark;
}

Value Value::missing(const Provenance& provenance, std::string path, YAML::Mark parent_mark) {
  Value value(provenance, YAML::Node(), std::move(path), parent_mark);
  value.present_ = false;
  value.mark_ = parent_mark;
  return value;
}

void Value::fail(const std::string& message) const { provenance_->fail(path_, mark_, message); }

void Value::fail_at_key(const std::string& message) const {
  provenance_->fail(path_, key_mark_, message);
}

void Value::fail_expected(const std::string& what) const {
  if (!present_) fail("expected " + what + " (required key is missing)");
  fail("expected " + what + ", got " + got());
}

std::string Value::got() const {
  if (!present_ || node_.IsNull()) return "nothing";
  if (node_.IsMap()) return node_.size() == 0 ? "an empty map" : "a map";
  if (node_.IsSequence()) return node_.size() == 0 ? "an empty list" : "a list";
  if (classify(node_).kind == ScalarKind::kString) return quote(node_.Scalar());
  return node_.Scalar();
}

double Value::number(const Limit& limit) const {
  const ScalarValue scalar = present_ ? classify(node_) : ScalarValue{};
  const bool numeric = scalar.kind == ScalarKind::kInt || scalar.kind == ScalarKind::kFloat;
  if (numeric && !std::isfinite(scalar.number)) {
    fail_expected("a finite number" + limit.describe());
  }
  if (!numeric || !limit.contains(scalar.number)) fail_expected("a number" + limit.describe());
  return scalar.number;
}

int Value::integer(const Limit& limit) const {
  const ScalarValue scalar = present_ ? classify(node_) : ScalarValue{};
  if (scalar.kind != ScalarKind::kInt || scalar.integer < std::numeric_limits<int>::min() ||
      scalar.integer > std::numeric_limits<int>::max() || !limit.contains(scalar.number)) {
    fail_expected("an integer" + limit.describe());
  }
  return static_cast<int>(scalar.integer);
}

bool Value::boolean_or(bool fallback) const {
  if (!present_) return fallback;
  const ScalarValue scalar = classify(node_);
  if (scalar.kind != ScalarKind::kBool) fail_expected("true or false");
  return scalar.boolean;
}

std::string Value::text(const std::string& what) const {
  if (!present_ || !node_.IsScalar() || node_.Scalar().empty()) fail_expected(what);
  return node_.Scalar();
}

bool is_valid_name(std::string_view text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), is_name_character) &&
         text.find_first_not_of('.') != std::string_view::npos;
}

std::string Value::name(bool allow_empty) const {
  if (!present_ || !node_.IsScalar()) fail_expected(kNameRule);
  const std::string& text = node_.Scalar();
  if (!(is_valid_name(text) || (text.empty() && allow_empty))) fail_expected(kNameRule);
  return text;
}

std::vector<Value> Value::list(const std::string& what) const {
  std::vector<Value> items;
  if (!present_ || node_.IsNull()) return items;
  if (!node_.IsSequence()) fail_expected(what);
  std::size_t index = 0;
  for (auto it = node_.begin(); it != node_.end(); ++it, ++index) {
    items.emplace_back(*provenance_, *it, index_path(path_, index), mark_);
  }
  return items;
}

Map Value::map(std::span<const std::string_view> allowed) const {
  return Map(*this, allowed, false, map_description(allowed));
}

Map Value::required_map(std::span<const std::string_view> allowed) const {
  if (!present_) fail_expected(map_description(allowed));
  return map(allowed);
}

Map Value::free_map(const std::string& what) const { return Map(*this, {}, true, what); }

Map::Map(const Value& self, std::span<const std::string_view> allowed, bool any_key,
         const std::string& what)
    : self_(self), allowed_(allowed.begin(), allowed.end()), any_key_(any_key) {
  const YAML::Node& node = self.node();
  if (!self.present() || node.IsNull()) return;
  if (!node.IsMap()) self.fail_expected(what);
  const Provenance& provenance = self.provenance();
  for (auto it = node.begin(); it != node.end(); ++it) {
    const YAML::Node key = it->first;
    if (!key.IsScalar()) {
      provenance.fail(self.path(), key.Mark(), "expected plain keys in " + what);
    }
    const std::string& name = key.Scalar();
    const std::string path = join_path(self.path(), name);
    if (!any_key_ && !allows(name)) {
      std::string message = "unknown key";
      if (const auto near = closest_spelling(name, allowed_)) {
        message += ", did you mean " + quote(*near) + "?";
      } else {
        message += ", expected one of: " + join(allowed_, ", ");
      }
      provenance.fail(path, key.Mark(), message, ScenarioError::Kind::kUnknownKey);
    }
    if (find(name) != nullptr) {
      provenance.fail(path, key.Mark(), "expected each key at most once, got it again");
    }
    entries_.emplace_back(name, Value(provenance, it->second, path, key.Mark()));
  }
}

Value Map::operator[](std::string_view key) const {
  if (!any_key_ && !allows(key)) {
    throw std::logic_error("schema reads undeclared key " + join_path(self_.path(), key));
  }
  if (const Value* value = find(key)) return *value;
  return Value::missing(self_.provenance(), join_path(self_.path(), key), self_.mark());
}

bool Map::allows(std::string_view key) const {
  return std::find(allowed_.begin(), allowed_.end(), key) != allowed_.end();
}

const Value* Map::find(std::string_view key) const {
  for (const auto& [name, value] : entries_) {
    if (name == key) return &value;
  }
  return nullptr;
}

}  // namespace iceplan
