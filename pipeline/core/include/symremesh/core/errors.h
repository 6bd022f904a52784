// Errors in three tiers (STYLE.md §5): bad input or I/O throws one of these typed exceptions with a
// one-line message for the user; an algorithm that cannot meet its goal returns a status in its
// result; internal invariants are assertions. Each exception maps to one documented exit code.
#pragma once

#include <stdexcept>
#include <string>

namespace symremesh {

enum class ExitCode : int {
  kSuccess = 0,
  kProcessingFailed = 1,
  kUsage = 2,
  kInvalidInput = 3,
  kOutputNotWritable = 4,
};

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  virtual ExitCode exitCode() const { return ExitCode::kProcessingFailed; }
};

// A bad option value or a contradictory combination of options.
class UsageError : public Error {
 public:
  using Error::Error;
  ExitCode exitCode() const override { return ExitCode::kUsage; }
};

// The input cannot be read or is not a usable mesh / planes file.
class InputError : public Error {
 public:
  using Error::Error;
  ExitCode exitCode() const override { return ExitCode::kInvalidInput; }
};

// The output cannot be written (missing folder, permissions, existing file without --force).
class OutputError : public Error {
 public:
  using Error::Error;
  ExitCode exitCode() const override { return ExitCode::kOutputNotWritable; }
};

// An algorithm failed in a way the input did not announce.
class ProcessingError : public Error {
 public:
  using Error::Error;
};

}  // namespace symremesh
