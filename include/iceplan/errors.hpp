// The errors a user can act on. The CLI maps them to exit codes (iceplan/exit_codes.hpp).
#pragma once

#include <stdexcept>
#include <string>

namespace iceplan {

// A problem in a scenario (or sweep) file or in a --set override. what() is the full
// message: "FILE:LINE:COLUMN: KEY: expected EXPECTED[, got GOT]" with the parts that are
// known (line and column are 0 when the value came from --set or was missing).
class ScenarioError : public std::runtime_error {
 public:
  // What is wrong: a value, or the key itself, which the schema does not have (a sweep reports
  // the latter where its axis names the key path, the former where it gives the value).
  enum class Kind { kBadValue, kUnknownKey };

  ScenarioError(std::string file, int line, int column, std::string key, std::string expected,
                Kind kind = Kind::kBadValue);

  const std::string& file() const { return file_; }
  int line() const { return line_; }      // 1-based; 0 when unknown
  int column() const { return column_; }  // 1-based; 0 when unknown
  const std::string& key() const { return key_; }
  const std::string& expected() const { return expected_; }
  Kind kind() const { return kind_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string key_;
  std::string expected_;
  Kind kind_;
};

// Input that is not a scenario: an output directory to read, an export option, ...
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An output could not be written: the disk is full, a directory is not writable, a rename
// failed. Not the user's input, and not the solver.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The solver could not be set up or run at all (not: did not converge; that is a status).
class SolveError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace iceplan
