// SPDX-License-Identifier: MIT
#include "core/error.h"

namespace illum {

int exitCodeFor(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::BadOption:
    case ErrorKind::FileNotFound:
    case ErrorKind::FileUnreadable:
    case ErrorKind::BadJson:
    case ErrorKind::BadScene:
    case ErrorKind::BadValue:
    case ErrorKind::ShaderCompile:
      return 2;
    case ErrorKind::OutputFailed:
    case ErrorKind::NoBackend:
    case ErrorKind::GlFailure:
    case ErrorKind::OutOfMemory:
      return 1;
    case ErrorKind::Interrupted:
      return 130;
  }
  return 1;
}

std::string Error::line() const {
  return "illum: error: " + (subject.empty() ? std::string() : subject + ": ") + message;
}

}  // namespace illum
