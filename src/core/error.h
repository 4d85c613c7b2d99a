// SPDX-License-Identifier: MIT
#pragma once

#include <cassert>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace illum {

// Every failure illum reports. Tests assert the kind, and the exact line where the line is what
// the user is promised (docs/bad-input.md lists them).
enum class ErrorKind {
  BadOption,     // a command-line option or its value
  FileNotFound,  // an input file that does not exist
  FileUnreadable,
  BadJson,   // not parseable as glTF JSON/GLB at all
  BadScene,  // parseable, but breaks the glTF schema or illum's extras
  BadValue,  // a value outside what the model allows (negative shininess, ...)
  ShaderCompile,
  OutputFailed,  // could not write an output file
  NoBackend,     // no GL context could be created
  GlFailure,     // the driver refused something it should not
  OutOfMemory,   // an allocation failed or would not fit in the memory left
  Interrupted,   // SIGINT or SIGTERM: stopped at a frame boundary
};

// Each exit code means one thing, so a CI job can tell a drifted frame (1) from broken input
// (2) and from a machine that could not render at all (3).
enum ExitCode : int {
  kExitSuccess = 0,
  kExitCheckFailed = 1,
  kExitBadInput = 2,
  kExitCouldNotRun = 3,
  kExitSignalBase = 128,  // plus the signal that stopped the run
};

struct ExitCodeRow {
  const char* code;  // "0", or "128 + N"
  const char* meaning;
};

// The table `illum --help`, the README and docs/model.md show (a test keeps them equal).
const std::vector<ExitCodeRow>& exitCodeTable();

// 2 for bad input, 3 for what stopped a run that was given good input, 130 for a signal
// (main uses the signal that actually came).
int exitCodeFor(ErrorKind kind);

struct Error {
  ErrorKind kind;
  std::string subject;  // the file or option the message is about
  std::string message;

  // "illum: error: <subject>: <message>", the one line the user sees.
  std::string line() const;
};

// Text from outside (a file name, a URI, a driver's log) made safe to print and to put in XML
// or JSON: well-formed UTF-8 is kept, and every byte that is not part of it, like every control
// character, is written as the four characters \xHH.
std::string displayText(std::string_view text);

// A value or the Error that prevented it; never a half-built value.
template <typename T>
class [[nodiscard]] Expected {
 public:
  Expected(T value) : state_(std::move(value)) {}
  Expected(Error error) : state_(std::move(error)) {}

  bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }

  T& value() & {
    assert(ok());
    return std::get<T>(state_);
  }
  T&& value() && {
    assert(ok());
    return std::get<T>(std::move(state_));
  }
  const T& value() const& {
    assert(ok());
    return std::get<T>(state_);
  }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }

  const Error& error() const {
    assert(!ok());
    return std::get<Error>(state_);
  }

 private:
  std::variant<T, Error> state_;
};

// For operations that return nothing but may fail.
struct Done {};
using Status = Expected<Done>;
inline Status success() {
  return Done{};
}

}  // namespace illum
