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
      return 1;
  }
  return 1;
}

const char* toString(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::BadOption:
      return "bad option";
    case ErrorKind::FileNotFound:
      return "file not found";
    case ErrorKind::FileUnreadable:
      return "file unreadable";
    case ErrorKind::BadJson:
      return "bad JSON";
    case ErrorKind::BadScene:
      return "bad scene";
    case ErrorKind::BadValue:
      return "bad value";
    case ErrorKind::ShaderCompile:
      return "shader compile";
    case ErrorKind::OutputFailed:
      return "output failed";
    case ErrorKind::NoBackend:
      return "no GL backend";
    case ErrorKind::GlFailure:
      return "GL failure";
  }
  return "unknown";
}

std::string Error::line() const {
  return "illum: error: " + (subject.empty() ? std::string() : subject + ": ") + message;
}

}  // namespace illum
