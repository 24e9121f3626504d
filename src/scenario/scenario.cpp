// Loading and validating scenario files.
//
// The schema is the read_* functions near the end of this file, one per section: each opens
// its map with the complete list of allowed keys (so unknown keys are caught before any value
// is read) and then reads every key with its type, limits and default. The machinery above
// them (Value, Map, Limit) turns a YAML tree into typed values or a ScenarioError that names
// the file, line, column, key path and what was expected.
#include "iceplan/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <tuple>
#include <utility>
#include <vector>

#include "iceplan/errors.hpp"
#include "text.hpp"

namespace iceplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr const char* kOverrideSource = "--set";
// A grid expands into rows * cols targets, each with its own NLP states: a typo such as
// `rows: 10000` should be a clear error, not an out-of-memory solve.
constexpr long long kMaxGridTargets = 10000;
// replan_every_s must be a whole number of segments; decimal inputs like 0.1 are not exact.
constexpr double kMultipleTolerance = 1e-9;

// ------------------------------------------------------------------------------------------
// Text helpers.

std::string format_number(double value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

std::string trim(std::string_view text) {
  const std::size_t first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return "";
  const std::size_t last = text.find_last_not_of(" \t");
  return std::string(text.substr(first, last - first + 1));
}

std::string count_of(std::size_t count, const std::string& noun) {
  return std::to_string(count) + " " + noun + (count == 1 ? "" : "s");
}

std::string join_path(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::string index_path(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

bool equal_ignoring_case(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

int edit_distance(std::string_view a, std::string_view b) {
  std::vector<int> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// The allowed spelling a misspelt word most likely meant, if any is close enough.
std::optional<std::string_view> closest_spelling(std::string_view word,
                                                 std::span<const std::string_view> allowed) {
  for (const std::string_view candidate : allowed) {
    if (equal_ignoring_case(word, candidate)) return candidate;
  }
  std::optional<std::string_view> best;
  int best_distance = 3;  // suggest only within distance 2
  for (const std::string_view candidate : allowed) {
    const int distance = edit_distance(word, candidate);
    if (distance < best_distance) {
      best = candidate;
      best_distance = distance;
    }
  }
  return best;
}

bool is_name_character(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '.' || c == '-';
}

// ------------------------------------------------------------------------------------------
// Scalars. yaml-cpp keeps every scalar as text, so the YAML 1.2 core schema is resolved here:
// it is what tells an int from a float from a string ("3" vs 3).

enum class ScalarKind { kNull, kBool, kInt, kFloat, kString };

struct ScalarValue {
  ScalarKind kind = ScalarKind::kString;
  long long integer = 0;
  double number = 0.0;
  bool boolean = false;
};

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

// ------------------------------------------------------------------------------------------
// Limits on numbers, which also describe themselves for error messages.

struct Limit {
  double lower = -kInf;
  double upper = kInf;
  bool lower_open = false;
  bool upper_open = false;

  bool contains(double value) const {
    const bool above = lower_open ? value > lower : value >= lower;
    const bool below = upper_open ? value < upper : value <= upper;
    return above && below;
  }

  // " > 0", " >= 0", " in [-90, 90]", or "" when any finite number will do.
  std::string describe() const {
    const bool has_lower = lower > -kInf;
    const bool has_upper = upper < kInf;
    if (has_lower && has_upper) {
      return std::string(" in ") + (lower_open ? "(" : "[") + format_number(lower) + ", " +
             format_number(upper) + (upper_open ? ")" : "]");
    }
    if (has_lower) return (lower_open ? " > " : " >= ") + format_number(lower);
    if (has_upper) return (upper_open ? " < " : " <= ") + format_number(upper);
    return "";
  }
};

constexpr Limit kAnyNumber{};
constexpr Limit kPositive{0.0, kInf, true, false};
constexpr Limit kNonNegative{0.0, kInf, false, false};
constexpr Limit closed(double lower, double upper) { return {lower, upper, false, false}; }
constexpr Limit open(double lower, double upper) { return {lower, upper, true, true}; }

// ------------------------------------------------------------------------------------------
// Enumerations: one table per enum gives both the parser and to_string().

template <typename E>
struct Spelling {
  const char* text;
  E value;
};

constexpr Spelling<ObjectiveKind> kObjectiveKinds[] = {
    {"quadratic", ObjectiveKind::kQuadratic},
    {"norm", ObjectiveKind::kNorm},
    {"exponential", ObjectiveKind::kExponential},
    {"uncertainty", ObjectiveKind::kUncertainty},
};
constexpr Spelling<HessianMode> kHessianModes[] = {
    {"exact", HessianMode::kExact},
    {"bfgs", HessianMode::kLimitedMemory},
};
constexpr Spelling<LinearSolverKind> kLinearSolvers[] = {
    {"structured", LinearSolverKind::kStructured},
    {"mumps", LinearSolverKind::kMumps},
};
constexpr Spelling<InitialGuessKind> kInitialGuesses[] = {
    {"straight", InitialGuessKind::kStraight},
    {"collocation", InitialGuessKind::kCollocation},
};
// planner.targets / planner.wind map onto PlannerModel's flags.
constexpr Spelling<bool> kPlannerTargetModels[] = {
    {"stationary", false},
    {"constant_velocity", true},
};
constexpr Spelling<bool> kPlannerWindModels[] = {
    {"none", false},
    {"known", true},
};

template <typename Table, typename E>
const char* spelling_of(const Table& table, E value) {
  for (const auto& spelling : table) {
    if (spelling.value == value) return spelling.text;
  }
  return "unknown";
}

// ------------------------------------------------------------------------------------------
// Provenance: nodes parsed from --set text carry marks into that text, not into the file, so
// which key paths came from overrides is tracked explicitly.

class Provenance {
 public:
  explicit Provenance(std::string file) : file_(std::move(file)) {}

  void add_override(std::string path) { overridden_.insert(std::move(path)); }

  // True when the path or any of its ancestors was set by an override.
  bool from_override(std::string_view path) const {
    for (std::size_t i = 1; i <= path.size(); ++i) {
      if (i == path.size() || path[i] == '.' || path[i] == '[') {
        if (overridden_.count(path.substr(0, i)) > 0) return true;
      }
    }
    return false;
  }

  [[noreturn]] void fail(const std::string& path, const YAML::Mark& mark,
                         const std::string& message) const {
    if (from_override(path)) throw ScenarioError(kOverrideSource, 0, 0, path, message);
    throw ScenarioError(file_, mark.line >= 0 ? mark.line + 1 : 0,
                        mark.column >= 0 ? mark.column + 1 : 0, path, message);
  }

 private:
  std::string file_;
  std::set<std::string, std::less<>> overridden_;
};

class Map;

// The node at one key path, or the absence of one (then problems are reported at the parent).
class Value {
 public:
  Value(const Provenance& provenance, YAML::Node node, std::string path, YAML::Mark fallback)
      : provenance_(&provenance), node_(std::move(node)), path_(std::move(path)), present_(true) {
    // A null value (`key:`) has the mark of whatever follows it; the key's mark is better.
    const YAML::Mark own = node_.Mark();
    mark_ = !node_.IsNull() && own.line >= 0 ? own : fallback;
  }

  static Value missing(const Provenance& provenance, std::string path, YAML::Mark parent_mark) {
    Value value(provenance, YAML::Node(), std::move(path), parent_mark);
    value.present_ = false;
    value.mark_ = parent_mark;
    return value;
  }

  bool present() const { return present_; }
  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }
  const YAML::Mark& mark() const { return mark_; }
  const Provenance& provenance() const { return *provenance_; }

  [[noreturn]] void fail(const std::string& message) const {
    provenance_->fail(path_, mark_, message);
  }

  [[noreturn]] void fail_expected(const std::string& what) const {
    if (!present_) fail("expected " + what + " (required key is missing)");
    fail("expected " + what + ", got " + got());
  }

  // How the value reads in a message: 'abc', -3, a map, a list, nothing.
  std::string got() const {
    if (!present_ || node_.IsNull()) return "nothing";
    if (node_.IsMap()) return "a map";
    if (node_.IsSequence()) return "a list";
    if (classify(node_).kind == ScalarKind::kString) return quote(node_.Scalar());
    return node_.Scalar();
  }

  double number(const Limit& limit = kAnyNumber) const {
    const ScalarValue scalar = present_ ? classify(node_) : ScalarValue{};
    const bool numeric = scalar.kind == ScalarKind::kInt || scalar.kind == ScalarKind::kFloat;
    if (numeric && !std::isfinite(scalar.number)) {
      fail_expected("a finite number" + limit.describe());
    }
    if (!numeric || !limit.contains(scalar.number)) fail_expected("a number" + limit.describe());
    return scalar.number;
  }

  double number_or(double fallback, const Limit& limit = kAnyNumber) const {
    return present_ ? number(limit) : fallback;
  }

  int integer(const Limit& limit) const {
    const ScalarValue scalar = present_ ? classify(node_) : ScalarValue{};
    if (scalar.kind != ScalarKind::kInt || scalar.integer < std::numeric_limits<int>::min() ||
        scalar.integer > std::numeric_limits<int>::max() || !limit.contains(scalar.number)) {
      fail_expected("an integer" + limit.describe());
    }
    return static_cast<int>(scalar.integer);
  }

  int integer_or(int fallback, const Limit& limit) const {
    return present_ ? integer(limit) : fallback;
  }

  bool boolean_or(bool fallback) const {
    if (!present_) return fallback;
    const ScalarValue scalar = classify(node_);
    if (scalar.kind != ScalarKind::kBool) fail_expected("true or false");
    return scalar.boolean;
  }

  // Any scalar, as written.
  std::string text_or(const std::string& fallback, const std::string& what) const {
    if (!present_) return fallback;
    if (!node_.IsScalar() || node_.Scalar().empty()) fail_expected(what);
    return node_.Scalar();
  }

  // Letters, digits, '_', '.', '-': names end up in file names and CSV headers.
  std::string name(bool allow_empty = false) const {
    const std::string what = "a name of letters, digits, '_', '.' and '-'";
    if (!present_ || !node_.IsScalar()) fail_expected(what);
    const std::string& text = node_.Scalar();
    if ((text.empty() && !allow_empty) ||
        !std::all_of(text.begin(), text.end(), is_name_character)) {
      fail_expected(what);
    }
    return text;
  }

  template <typename Table>
  auto choice(const Table& table) const {
    std::vector<std::string_view> spellings;
    for (const auto& spelling : table) spellings.emplace_back(spelling.text);
    const std::string what = "one of " + join(spellings, ", ");
    if (!present_ || !node_.IsScalar()) fail_expected(what);
    for (const auto& spelling : table) {
      if (node_.Scalar() == spelling.text) return spelling.value;
    }
    std::string message = "expected " + what + ", got " + got();
    if (const auto near = closest_spelling(node_.Scalar(), spellings)) {
      message += "; did you mean " + quote(*near) + "?";
    }
    fail(message);
  }

  template <typename Table, typename E>
  E choice_or(E fallback, const Table& table) const {
    return present_ ? choice(table) : fallback;
  }

  // Absent or null reads as an empty list.
  std::vector<Value> list(const std::string& what) const {
    std::vector<Value> items;
    if (!present_ || node_.IsNull()) return items;
    if (!node_.IsSequence()) fail_expected(what);
    std::size_t index = 0;
    for (auto it = node_.begin(); it != node_.end(); ++it, ++index) {
      items.emplace_back(*provenance_, *it, index_path(path_, index), mark_);
    }
    return items;
  }

  // Absent or null reads as an empty map; the allowed keys are checked at once.
  Map map(std::span<const std::string_view> allowed) const;
  // The same for a section that must be given.
  Map required_map(std::span<const std::string_view> allowed) const;
  // A map with free keys (solver.ipopt).
  Map free_map(const std::string& what) const;

 private:
  const Provenance* provenance_;
  YAML::Node node_;
  std::string path_;
  YAML::Mark mark_;
  bool present_;
};

// A map whose keys have been checked: all allowed, none twice.
class Map {
 public:
  Map(const Value& self, std::span<const std::string_view> allowed, bool any_key,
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
        provenance.fail(path, key.Mark(), message);
      }
      if (find(name) != nullptr) {
        provenance.fail(path, key.Mark(), "expected each key at most once, got it again");
      }
      entries_.emplace_back(name, Value(provenance, it->second, path, key.Mark()));
    }
  }

  const Value& self() const { return self_; }

  bool has(std::string_view key) const { return find(key) != nullptr; }

  // Reading a key the section does not declare is a bug in the schema, not in the file.
  Value operator[](std::string_view key) const {
    if (!any_key_ && !allows(key)) {
      throw std::logic_error("scenario schema reads undeclared key " +
                             join_path(self_.path(), key));
    }
    if (const Value* value = find(key)) return *value;
    return Value::missing(self_.provenance(), join_path(self_.path(), key), self_.mark());
  }

  const std::vector<std::pair<std::string, Value>>& entries() const { return entries_; }

 private:
  bool allows(std::string_view key) const {
    return std::find(allowed_.begin(), allowed_.end(), key) != allowed_.end();
  }

  const Value* find(std::string_view key) const {
    for (const auto& [name, value] : entries_) {
      if (name == key) return &value;
    }
    return nullptr;
  }

  Value self_;
  std::vector<std::string_view> allowed_;
  bool any_key_;
  std::vector<std::pair<std::string, Value>> entries_;
};

std::string map_description(std::span<const std::string_view> allowed) {
  return "a map with keys " + join(allowed, ", ");
}

Map Value::map(std::span<const std::string_view> allowed) const {
  return Map(*this, allowed, false, map_description(allowed));
}

Map Value::required_map(std::span<const std::string_view> allowed) const {
  if (!present_) fail_expected(map_description(allowed));
  return map(allowed);
}

Map Value::free_map(const std::string& what) const { return Map(*this, {}, true, what); }

// ------------------------------------------------------------------------------------------
// The schema: the allowed keys of every section, then one reader per section.

template <std::size_t N, std::size_t M>
constexpr std::array<std::string_view, N + M> concat(const std::array<std::string_view, N>& a,
                                                     const std::array<std::string_view, M>& b) {
  std::array<std::string_view, N + M> out{};
  std::copy(a.begin(), a.end(), out.begin());
  std::copy(b.begin(), b.end(), out.begin() + N);
  return out;
}

constexpr std::array<std::string_view, 13> kTopKeys = {
    "name",          "horizon", "uav",  "targets", "uncertainty", "objective", "solver",
    "initial_guess", "output",  "wind", "planner", "geo",         "mpc"};
constexpr std::array<std::string_view, 2> kHorizonKeys = {"segments", "segment_length_s"};
constexpr std::array<std::string_view, 2> kUavKeys = {"start", "bounds"};
constexpr std::array<std::string_view, 4> kStartKeys = {"north_m", "east_m", "speed_mps",
                                                        "heading_rad"};
constexpr std::array<std::string_view, 3> kBoundsKeys = {"speed_mps", "accel_mps2", "bank_deg"};

// The `uncertainty:` keys, which every target and grid may also override.
struct UncertaintyField {
  std::string_view key;
  double UncertaintyModel::*member;
  Limit limit;
};
constexpr std::array<UncertaintyField, 5> kUncertaintyFields = {{
    {"alpha", &UncertaintyModel::alpha, kAnyNumber},
    {"b", &UncertaintyModel::b, kNonNegative},
    {"k", &UncertaintyModel::k, kNonNegative},
    {"gamma", &UncertaintyModel::gamma, kAnyNumber},
    {"initial", &UncertaintyModel::initial, kNonNegative},
}};
constexpr std::array<std::string_view, kUncertaintyFields.size()> kUncertaintyKeys = [] {
  std::array<std::string_view, kUncertaintyFields.size()> keys{};
  for (std::size_t i = 0; i < keys.size(); ++i) keys[i] = kUncertaintyFields[i].key;
  return keys;
}();
constexpr auto kPerTargetKeys =
    concat(std::array<std::string_view, 3>{"drift_north_mps", "drift_east_mps", "exponential_k"},
           kUncertaintyKeys);
// "grid" is listed so that a misspelt grid entry gets a suggestion; read_targets() handles it.
constexpr auto kTargetKeys =
    concat(std::array<std::string_view, 4>{"name", "north_m", "east_m", "grid"}, kPerTargetKeys);
constexpr auto kGridKeys =
    concat(std::array<std::string_view, 6>{"origin_north_m", "origin_east_m", "rows", "cols",
                                           "spacing_m", "name_prefix"},
           kPerTargetKeys);

constexpr std::array<std::string_view, 4> kObjectiveKeys = {"kind", "weights", "exponential_k",
                                                            "weights_by_kind"};
constexpr std::array<std::string_view, 3> kWeightKeys = {"target", "accel", "bank"};
constexpr std::array<std::string_view, 5> kSolverKeys = {"hessian", "linear_solver", "tol",
                                                         "max_iter", "ipopt"};
constexpr std::array<std::string_view, 2> kWindKeys = {"north_mps", "east_mps"};
constexpr std::array<std::string_view, 2> kPlannerKeys = {"targets", "wind"};
constexpr std::array<std::string_view, 4> kGeoKeys = {"origin_lat_deg", "origin_lon_deg",
                                                      "origin_alt_m", "altitude_m"};
constexpr std::array<std::string_view, 6> kMpcKeys = {
    "duration_s", "replan_every_s", "target_update_every_s",
    "warm_start", "max_cpu_time_s", "inject_failures_at_steps"};

double degrees_to_radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

Horizon read_horizon(const Value& value) {
  const Map map = value.required_map(kHorizonKeys);
  Horizon horizon;
  horizon.segments = map["segments"].integer(kPositive);
  horizon.segment_length_s = map["segment_length_s"].number(kPositive);
  return horizon;
}

// [lower, upper] with lower < upper, each end within `each`; nullopt when absent.
std::optional<std::pair<double, double>> read_interval(const Value& value, const Limit& each) {
  if (!value.present()) return std::nullopt;
  const std::string what = "a list [lower, upper] of two numbers" + each.describe();
  const std::vector<Value> ends = value.list(what);
  if (ends.size() != 2) {
    if (!value.node().IsSequence()) value.fail_expected(what);
    value.fail("expected " + what + ", got a list of " + count_of(ends.size(), "element"));
  }
  const double lower = ends[0].number(each);
  const double upper = ends[1].number(each);
  if (!(lower < upper)) {
    value.fail("expected [lower, upper] with lower < upper, got [" + format_number(lower) + ", " +
               format_number(upper) + "]");
  }
  return std::make_pair(lower, upper);
}

void read_uav(const Value& value, Scenario& scenario) {
  const Map uav = value.required_map(kUavKeys);

  const Map start = uav["start"].required_map(kStartKeys);
  scenario.start.north_m = start["north_m"].number();
  scenario.start.east_m = start["east_m"].number();
  scenario.start.speed_mps = start["speed_mps"].number();
  scenario.start.heading_rad = start["heading_rad"].number();

  const Map bounds = uav["bounds"].map(kBoundsKeys);
  UavBounds& b = scenario.bounds;
  if (const auto speed = read_interval(bounds["speed_mps"], kPositive)) {
    std::tie(b.speed_min_mps, b.speed_max_mps) = *speed;
  }
  if (const auto accel = read_interval(bounds["accel_mps2"], kAnyNumber)) {
    std::tie(b.accel_min_mps2, b.accel_max_mps2) = *accel;
  }
  // A bank of +-90 degrees is a knife edge: the turn-rate term g tan(phi) / V blows up.
  if (const auto bank = read_interval(bounds["bank_deg"], open(-90.0, 90.0))) {
    b.bank_min_rad = degrees_to_radians(bank->first);
    b.bank_max_rad = degrees_to_radians(bank->second);
  }

  // The start is node 0 of the NLP, whose speed is bounded: outside the bounds is infeasible.
  const double speed = scenario.start.speed_mps;
  if (speed < b.speed_min_mps || speed > b.speed_max_mps) {
    start["speed_mps"].fail("expected a speed within uav.bounds.speed_mps [" +
                            format_number(b.speed_min_mps) + ", " + format_number(b.speed_max_mps) +
                            "], got " + format_number(speed));
  }
}

void read_uncertainty_fields(const Map& map, UncertaintyModel& model) {
  for (const UncertaintyField& field : kUncertaintyFields) {
    model.*field.member = map[field.key].number_or(model.*field.member, field.limit);
  }
}

Weights read_weights(const Value& value) {
  const Map weights = value.required_map(kWeightKeys);
  Weights result;
  result.target = weights["target"].number(kNonNegative);
  result.accel = weights["accel"].number(kNonNegative);
  result.bank = weights["bank"].number(kNonNegative);
  return result;
}

void read_objective(const Value& value, Scenario& scenario) {
  const Map map = value.required_map(kObjectiveKeys);
  scenario.objective.kind = map["kind"].choice(kObjectiveKinds);
  scenario.objective.weights = read_weights(map["weights"]);
  std::array<std::string_view, std::size(kObjectiveKinds)> kinds{};
  for (std::size_t i = 0; i < kinds.size(); ++i) kinds[i] = kObjectiveKinds[i].text;
  const Map by_kind = map["weights_by_kind"].map(kinds);
  for (const Spelling<ObjectiveKind>& kind : kObjectiveKinds) {
    if (by_kind.has(kind.text)) {
      scenario.objective.weights_by_kind[kind.value] = read_weights(by_kind[kind.text]);
    }
  }
  scenario.exponential_k = map["exponential_k"].number_or(scenario.exponential_k, kPositive);
}

// The keys a target and a grid share, read over the scenario-wide values in `base`.
Target read_target_options(const Map& map, const Target& base) {
  Target target = base;
  target.drift_north_mps = map["drift_north_mps"].number_or(target.drift_north_mps);
  target.drift_east_mps = map["drift_east_mps"].number_or(target.drift_east_mps);
  read_uncertainty_fields(map, target.uncertainty);
  target.exponential_k = map["exponential_k"].number_or(target.exponential_k, kPositive);
  return target;
}

std::vector<Target> read_targets(const Value& value, const Target& base) {
  std::vector<Target> targets;
  std::map<std::string, std::string> first_use;  // target name -> key path that defined it
  auto add = [&](Target target, const Value& where) {
    const auto [it, inserted] = first_use.emplace(target.name, where.path());
    if (!inserted) {
      where.fail("expected unique target names, got " + quote(target.name) + " again (first at " +
                 it->second + ")");
    }
    targets.push_back(std::move(target));
  };

  for (const Value& entry : value.list("a list of targets")) {
    const Map map = entry.map(kTargetKeys);
    if (!map.has("grid")) {
      const std::string name = map["name"].name();
      const double north_m = map["north_m"].number();
      const double east_m = map["east_m"].number();
      Target target = read_target_options(map, base);
      target.name = name;
      target.north_m = north_m;
      target.east_m = east_m;
      add(std::move(target), map["name"]);
      continue;
    }

    for (const auto& [key, other] : map.entries()) {
      if (key != "grid") other.fail("unexpected key beside 'grid': a grid's keys go inside grid:");
    }
    const Value grid_value = map["grid"];
    const Map grid = grid_value.required_map(kGridKeys);
    const double origin_north_m = grid["origin_north_m"].number();
    const double origin_east_m = grid["origin_east_m"].number();
    const int rows = grid["rows"].integer(kPositive);
    const int cols = grid["cols"].integer(kPositive);
    const double spacing_m = grid["spacing_m"].number(kPositive);
    const std::string prefix =
        grid["name_prefix"].present() ? grid["name_prefix"].name(true) : "grid";
    if (static_cast<long long>(rows) * cols > kMaxGridTargets) {
      grid_value.fail("expected at most " + std::to_string(kMaxGridTargets) +
                      " targets (rows * cols), got " + std::to_string(rows) + " * " +
                      std::to_string(cols));
    }
    const Target prototype = read_target_options(grid, base);
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) {
        Target target = prototype;
        target.name = prefix + std::to_string(r) + "_" + std::to_string(c);
        target.north_m = origin_north_m + r * spacing_m;
        target.east_m = origin_east_m + c * spacing_m;
        add(std::move(target), grid_value);
      }
    }
  }
  return targets;
}

// Ipopt has string, integer and numeric options; the YAML type says which one is meant.
std::variant<std::string, int, double> read_ipopt_value(const Value& value) {
  if (!value.node().IsScalar()) {
    value.fail_expected("a single option value (a string, an integer or a number)");
  }
  const ScalarValue scalar = classify(value.node());
  switch (scalar.kind) {
    case ScalarKind::kInt:
      if (scalar.integer < std::numeric_limits<int>::min() ||
          scalar.integer > std::numeric_limits<int>::max()) {
        value.fail_expected("an integer option within the range of int");
      }
      return static_cast<int>(scalar.integer);
    case ScalarKind::kFloat:
      if (!std::isfinite(scalar.number)) value.fail_expected("a finite number");
      return scalar.number;
    case ScalarKind::kBool:  // Ipopt's yes/no options
      return std::string(scalar.boolean ? "yes" : "no");
    case ScalarKind::kNull:
    case ScalarKind::kString:
      break;
  }
  return value.node().Scalar();
}

SolverSettings read_solver(const Value& value) {
  const Map map = value.map(kSolverKeys);
  SolverSettings solver;
  solver.hessian = map["hessian"].choice_or(solver.hessian, kHessianModes);
  solver.linear_solver = map["linear_solver"].choice_or(solver.linear_solver, kLinearSolvers);
  solver.tol = map["tol"].number_or(solver.tol, kPositive);
  solver.max_iter = map["max_iter"].integer_or(solver.max_iter, kNonNegative);
  const Map ipopt = map["ipopt"].free_map("a map of Ipopt option names to values");
  for (const auto& [name, option] : ipopt.entries()) {
    solver.ipopt.push_back(IpoptOption{name, read_ipopt_value(option)});
  }
  return solver;
}

Wind read_wind(const Value& value) {
  const Map map = value.map(kWindKeys);
  Wind wind;
  wind.north_mps = map["north_mps"].number_or(wind.north_mps);
  wind.east_mps = map["east_mps"].number_or(wind.east_mps);
  return wind;
}

PlannerModel read_planner(const Value& value) {
  const Map map = value.map(kPlannerKeys);
  PlannerModel planner;
  planner.targets_constant_velocity =
      map["targets"].choice_or(planner.targets_constant_velocity, kPlannerTargetModels);
  planner.wind_known = map["wind"].choice_or(planner.wind_known, kPlannerWindModels);
  return planner;
}

GeoReference read_geo(const Value& value) {
  const Map map = value.map(kGeoKeys);
  GeoReference geo;
  geo.origin_lat_deg = map["origin_lat_deg"].number(closed(-90.0, 90.0));
  geo.origin_lon_deg = map["origin_lon_deg"].number(closed(-180.0, 180.0));
  geo.origin_alt_m = map["origin_alt_m"].number_or(geo.origin_alt_m);
  geo.altitude_m = map["altitude_m"].number_or(geo.altitude_m);
  return geo;
}

MpcSettings read_mpc(const Value& value, const Horizon& horizon) {
  const Map map = value.map(kMpcKeys);
  MpcSettings mpc;
  mpc.duration_s = map["duration_s"].number_or(mpc.duration_s, kPositive);
  const Value replan = map["replan_every_s"];
  mpc.replan_every_s = replan.number_or(mpc.replan_every_s, kPositive);
  mpc.target_update_every_s =
      map["target_update_every_s"].number_or(mpc.target_update_every_s, kPositive);
  mpc.warm_start = map["warm_start"].boolean_or(mpc.warm_start);
  mpc.max_cpu_time_s = map["max_cpu_time_s"].number_or(mpc.max_cpu_time_s, kPositive);
  for (const Value& step : map["inject_failures_at_steps"].list("a list of solve indices >= 0")) {
    mpc.inject_failures_at_steps.push_back(step.integer(kNonNegative));
  }

  // The plant flies whole segments of each plan, and never past its end.
  const std::string given =
      format_number(mpc.replan_every_s) + (replan.present() ? "" : " (the default)");
  const double segment_s = horizon.segment_length_s;
  const double steps = std::round(mpc.replan_every_s / segment_s);
  if (steps < 1.0 ||
      std::abs(mpc.replan_every_s - steps * segment_s) > kMultipleTolerance * mpc.replan_every_s) {
    replan.fail("expected a multiple of horizon.segment_length_s (" + format_number(segment_s) +
                " s), got " + given);
  }
  const double horizon_s = horizon.segments * segment_s;
  if (mpc.replan_every_s > horizon_s * (1.0 + kMultipleTolerance)) {
    replan.fail("expected at most the planning horizon of " + format_number(horizon_s) +
                " s (horizon.segments * horizon.segment_length_s), got " + given);
  }
  return mpc;
}

Scenario read_scenario(const Value& root) {
  const Map top = root.map(kTopKeys);
  Scenario scenario;
  scenario.name = top["name"].name();
  scenario.horizon = read_horizon(top["horizon"]);
  read_uav(top["uav"], scenario);
  read_uncertainty_fields(top["uncertainty"].map(kUncertaintyKeys), scenario.uncertainty);
  read_objective(top["objective"], scenario);

  Target base;
  base.uncertainty = scenario.uncertainty;
  base.exponential_k = scenario.exponential_k;
  const Value targets = top["targets"];
  scenario.targets = read_targets(targets, base);
  // Every objective kind measures the UAV against targets: without one there is no problem.
  if (scenario.targets.empty()) {
    targets.fail(std::string("expected at least one target (objective.kind ") +
                 to_string(scenario.objective.kind) + " is defined by distances to targets)");
  }

  scenario.solver = read_solver(top["solver"]);
  scenario.initial_guess = top["initial_guess"].choice_or(scenario.initial_guess, kInitialGuesses);
  scenario.output_dir = top["output"].text_or("out/" + scenario.name, "an output directory path");
  scenario.wind = read_wind(top["wind"]);
  scenario.planner = read_planner(top["planner"]);
  if (top["geo"].present()) scenario.geo = read_geo(top["geo"]);
  if (top["mpc"].present()) scenario.mpc = read_mpc(top["mpc"], scenario.horizon);
  return scenario;
}

// ------------------------------------------------------------------------------------------
// Overrides.

// One step of a key path: a map key, or a list index. A bare number ("targets.0") is an index
// when the node it applies to is a list, and a key otherwise.
struct PathStep {
  std::string key;
  bool bracketed = false;  // written as [N]
};

[[noreturn]] void fail_key_path(const std::string& key_path) {
  throw ScenarioError(kOverrideSource, 0, 0, key_path,
                      "expected a key path like horizon.segments or targets[0].north_m");
}

std::vector<PathStep> parse_key_path(const std::string& key_path) {
  std::vector<PathStep> steps;
  std::size_t i = 0;
  while (true) {
    const std::size_t end = key_path.find_first_of(".[", i);
    const std::string key = key_path.substr(i, end == std::string::npos ? end : end - i);
    if (key.empty()) fail_key_path(key_path);
    steps.push_back({key, false});
    i = end;
    while (i != std::string::npos && key_path[i] == '[') {
      const std::size_t close = key_path.find(']', i);
      if (close == std::string::npos) fail_key_path(key_path);
      const std::string digits = key_path.substr(i + 1, close - i - 1);
      if (digits.empty() || !std::all_of(digits.begin(), digits.end(), is_digit)) {
        fail_key_path(key_path);
      }
      steps.push_back({digits, true});
      i = close + 1 < key_path.size() ? close + 1 : std::string::npos;
    }
    if (i == std::string::npos) return steps;
    if (key_path[i] != '.') fail_key_path(key_path);
    ++i;
  }
}

std::string node_kind(const YAML::Node& node) {
  if (node.IsMap()) return "a map";
  if (node.IsSequence()) return "a list";
  return "a single value";
}

// Writes the override into the tree as if it had been in the file, creating missing maps.
void apply_override(YAML::Node& root, const Override& override_value, Provenance& provenance) {
  const std::string& key_path = override_value.key_path;
  const std::vector<PathStep> steps = parse_key_path(key_path);
  YAML::Node value;
  try {
    value = YAML::Load(override_value.value);
  } catch (const YAML::ParserException& error) {
    throw ScenarioError(
        kOverrideSource, 0, 0, key_path,
        "expected a YAML value, got " + quote(override_value.value) + " (" + error.msg + ")");
  }

  // An empty document has no node to share; give the walk below a map to write into.
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  // yaml-cpp nodes are references: walk with reset(), since assignment would overwrite.
  YAML::Node node;
  node.reset(root);
  std::string path;
  for (std::size_t s = 0; s < steps.size(); ++s) {
    const PathStep& step = steps[s];
    const bool last = s + 1 == steps.size();
    const bool empty = !node.IsDefined() || node.IsNull();
    const bool is_index =
        step.bracketed ||
        (node.IsSequence() && std::all_of(step.key.begin(), step.key.end(), is_digit));
    const std::string parent = path;
    YAML::Node child;
    if (is_index) {
      if (!empty && !node.IsSequence()) {
        provenance.fail(
            parent, node.Mark(),
            "expected a list (--set " + key_path + " indexes it), got " + node_kind(node));
      }
      std::size_t index = 0;
      const auto result =
          std::from_chars(step.key.data(), step.key.data() + step.key.size(), index);
      const std::size_t size = empty ? 0 : node.size();
      if (result.ec != std::errc() || index > size) {
        throw ScenarioError(kOverrideSource, 0, 0, key_path,
                            "expected an index <= " + std::to_string(size) + " (the list has " +
                                count_of(size, "element") + "; index " + std::to_string(size) +
                                " appends one), got " + step.key);
      }
      path = index_path(parent, index);
      if (index == size) {
        node.push_back(last ? value : YAML::Node());
        provenance.add_override(path);
      } else if (last) {
        node[index] = value;
      }
      child.reset(node[index]);
    } else {
      if (!empty && !node.IsMap()) {
        provenance.fail(
            parent, node.Mark(),
            "expected a map (--set " + key_path + " sets a key inside it), got " + node_kind(node));
      }
      path = join_path(parent, step.key);
      if (last) {
        node[step.key] = value;
      } else if (!node[step.key].IsDefined() || node[step.key].IsNull()) {
        provenance.add_override(path);  // created by the override, so reported as --set
      }
      child.reset(node[step.key]);
    }
    node.reset(child);
  }
  provenance.add_override(path);
}

YAML::Node parse_document(const std::string& text, const std::string& origin) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& error) {
    throw ScenarioError(origin, error.mark.line + 1, error.mark.column + 1, "",
                        "invalid YAML: " + error.msg);
  }
}

}  // namespace

Weights thesis_typical_weights(ObjectiveKind kind) {
  switch (kind) {
    case ObjectiveKind::kQuadratic:
      return {10.0, 120.0, 5.0};
    case ObjectiveKind::kNorm:
      return {10.0, 100.0, 1.0};
    case ObjectiveKind::kExponential:
      return {100.0, 1.0, 1.0};
    case ObjectiveKind::kUncertainty:
      break;
  }
  return {10.0, 1.0, 0.1};
}

std::map<ObjectiveKind, Weights> thesis_weights_by_kind() {
  std::map<ObjectiveKind, Weights> table;
  for (const Spelling<ObjectiveKind>& kind : kObjectiveKinds) {
    table[kind.value] = thesis_typical_weights(kind.value);
  }
  return table;
}

const char* to_string(ObjectiveKind kind) { return spelling_of(kObjectiveKinds, kind); }
const char* to_string(HessianMode mode) { return spelling_of(kHessianModes, mode); }
const char* to_string(LinearSolverKind kind) { return spelling_of(kLinearSolvers, kind); }
const char* to_string(InitialGuessKind kind) { return spelling_of(kInitialGuesses, kind); }

void check_key_path(const std::string& key_path) { parse_key_path(key_path); }

Override parse_override(const std::string& text) {
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos) {
    throw ScenarioError(kOverrideSource, 0, 0, "", "expected key.path=value, got " + quote(text));
  }
  Override result;
  result.key_path = trim(text.substr(0, equals));
  if (result.key_path.empty()) {
    throw ScenarioError(kOverrideSource, 0, 0, "",
                        "expected key.path=value with a key path before '=', got " + quote(text));
  }
  check_key_path(result.key_path);  // report a malformed path now, before any file is read
  result.value = text.substr(equals + 1);
  return result;
}

Scenario load_scenario_text(const std::string& yaml_text, const std::string& origin,
                            const std::vector<Override>& overrides) {
  YAML::Node root = parse_document(yaml_text, origin);
  Provenance provenance(origin);
  try {
    for (const Override& override_value : overrides) {
      apply_override(root, override_value, provenance);
    }
  } catch (const YAML::Exception& error) {
    // Defensive: the walk above checks node types, so yaml-cpp should have nothing to reject.
    throw ScenarioError(kOverrideSource, 0, 0, "", std::string("cannot apply: ") + error.what());
  }
  return read_scenario(Value(provenance, root, "", YAML::Mark()));
}

std::string read_scenario_file(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw ScenarioError(path, 0, 0, "", "cannot open file: it is a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path, 0, 0, "", "cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ScenarioError(path, 0, 0, "", "cannot read file");
  return text.str();
}

Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides) {
  Scenario scenario = load_scenario_text(read_scenario_file(path), path, overrides);
  scenario.source_path = path;
  return scenario;
}

}  // namespace iceplan
