#pragma once
// The three kinds of failure a user can meet, each with its exit code.
// Raise them at the boundary (argument parsing, file readers, config validation, run checks)
// with a one-line message that names the file, key or value and what is allowed.
#include <stdexcept>
#include <string>

namespace shellfrag {

// Base of every error shellfrag reports to a user; what() is the one-line message.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  [[nodiscard]] virtual int exit_code() const noexcept = 0;
};

// The command line was wrong: unknown option or subcommand, missing or malformed argument.
class UsageError : public Error {
 public:
  using Error::Error;
  [[nodiscard]] int exit_code() const noexcept override { return 2; }
};

// A file or value given by the user is missing, unreadable, corrupt or out of range.
class InputError : public Error {
 public:
  using Error::Error;
  [[nodiscard]] int exit_code() const noexcept override { return 1; }
};

// A computation failed: non-finite state, unstable time step, a fit that did not converge.
class NumericalError : public Error {
 public:
  using Error::Error;
  [[nodiscard]] int exit_code() const noexcept override { return 1; }
};

// ": No space left on device" for the current errno, "" when errno is 0: appended to a
// message about a failed system call (set errno = 0 before the call when it may not set it).
std::string errno_reason();

}  // namespace shellfrag
