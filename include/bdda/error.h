// Errors of bdda. Every error a user can cause names its source: file, line, column and cause.
#pragma once

#include <stdexcept>
#include <string>

namespace bdda {

// A value that breaks a rule (a knot vector that is not clamped, a weight <= 0, ...).
class ValidationError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Bad input from a file: what() reads "FILE:LINE:COL: error: CAUSE" (line/column 0 = unknown).
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, int column, std::string cause);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& cause() const { return cause_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string cause_;
};

}  // namespace bdda
