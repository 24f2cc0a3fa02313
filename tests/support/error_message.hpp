#pragma once
// The message of the error a piece of code throws, for tests that check what it says.
#include <string>
#include <utility>

namespace shellfrag::testing {

// What `body` throws as an `Error` says, or "(no error)" when it throws nothing. Any other
// exception passes through, so that the test fails on it.
template <typename Error, typename Body>
std::string error_message_of(Body&& body) {
  try {
    std::forward<Body>(body)();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace shellfrag::testing
