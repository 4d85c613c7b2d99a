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
      return kExitBadInput;
    case ErrorKind::OutputFailed:
    case ErrorKind::NoBackend:
    case ErrorKind::GlFailure:
    case ErrorKind::OutOfMemory:
      return kExitCouldNotRun;
    case ErrorKind::Interrupted:
      return kExitSignalBase + 2;  // SIGINT
  }
  return kExitCouldNotRun;
}

const std::vector<ExitCodeRow>& exitCodeTable() {
  static const std::vector<ExitCodeRow> table = {
      {"0", "success, warnings included"},
      {"1",
       "a check failed: a frame over a threshold (`illum compare`, `illum render --check`); "
       "the output and the reports name the frame and the figure"},
      {"2",
       "bad input: an unknown command or option, a bad value, a missing, unreadable or "
       "invalid scene, golden or frame, a shader that does not compile, an output path "
       "that would overwrite an input; one line names the file or option"},
      {"3",
       "could not run: no usable GL backend, no display for the viewer, an output that "
       "cannot be written, ffmpeg missing or failing, a GL failure, out of memory"},
      {"128 + N",
       "signal N (SIGINT 130, SIGTERM 143, SIGHUP 129) stopped `illum render` at a "
       "frame boundary; every frame written is whole"},
  };
  return table;
}

std::string displayText(std::string_view text) {
  std::string out;
  const auto escape = [&](unsigned char byte) {
    static const char kHex[] = "0123456789abcdef";
    out += "\\x";
    out += kHex[byte >> 4];
    out += kHex[byte & 15];
  };
  const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char lead = bytes[i];
    if (lead < 0x20 || lead == 0x7f) {
      escape(lead);
      ++i;
      continue;
    }
    // The length of a well-formed sequence (RFC 3629: no overlong forms, no surrogates, at
    // most U+10FFFF), or 0.
    std::size_t length = lead < 0x80                    ? 1
                         : lead >= 0xc2 && lead <= 0xdf ? 2
                         : lead >= 0xe0 && lead <= 0xef ? 3
                         : lead >= 0xf0 && lead <= 0xf4 ? 4
                                                        : 0;
    if (length > 1) {
      if (i + length > text.size()) length = 0;
      for (std::size_t k = 1; k < length; ++k)
        if ((bytes[i + k] & 0xc0) != 0x80) length = 0;
      if (length >= 3) {
        const unsigned char second = bytes[i + 1];
        if ((lead == 0xe0 && second < 0xa0) || (lead == 0xed && second > 0x9f) ||
            (lead == 0xf0 && second < 0x90) || (lead == 0xf4 && second > 0x8f))
          length = 0;
      }
    }
    if (length == 0) {
      escape(lead);
      ++i;
      continue;
    }
    out.append(text.substr(i, length));
    i += length;
  }
  return out;
}

std::string Error::line() const {
  return "illum: error: " + (subject.empty() ? std::string() : subject + ": ") + message;
}

}  // namespace illum
