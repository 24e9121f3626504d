#include "iceplan/errors.hpp"

#include <sstream>
#include <utility>

namespace iceplan {
namespace {

std::string format_scenario_error(const std::string& file, int line, int column,
                                  const std::string& key, const std::string& expected) {
  std::ostringstream message;
  message << (file.empty() ? "<scenario>" : file);
  if (line > 0) {
    message << ':' << line;
    if (column > 0) message << ':' << column;
  }
  message << ": ";
  if (!key.empty()) message << key << ": ";
  message << expected;
  return message.str();
}

}  // namespace

ScenarioError::ScenarioError(std::string file, int line, int column, std::string key,
                             std::string expected, Kind kind)
    : std::runtime_error(format_scenario_error(file, line, column, key, expected)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_(std::move(key)),
      expected_(std::move(expected)),
      kind_(kind) {}

}  // namespace iceplan
