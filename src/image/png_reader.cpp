// SPDX-License-Identifier: MIT
#include "image/png.h"

#include "core/file_read.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <new>

namespace illum {
namespace {

struct ReadState {
  char message[256] = "";
  char lastWarning[256] = "";  // libpng says why IHDR is invalid in a warning first
  bool outOfMemory = false;    // a runtime failure (exit 1), not a corrupt file
};

void onError(png_structp png, png_const_charp message) {
  auto* state = static_cast<ReadState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", message);
  // libpng's own allocation failures: "Out of memory", "Insufficient memory", ... (no object
  // with a destructor here: the longjmp below would skip it)
  state->outOfMemory |= std::strstr(message, "memory") != nullptr;
  png_longjmp(png, 1);
}

// Warnings (a bad CRC on an ancillary chunk, an unknown chunk) do not stop the decode; the
// last one is kept, since it often names the cause of the error that follows.
void onWarning(png_structp png, png_const_charp message) {
  auto* state = static_cast<ReadState*>(png_get_error_ptr(png));
  std::snprintf(state->lastWarning, sizeof state->lastWarning, "%s", message);
}

// libpng reports errors by longjmp back to the setjmp below. Nothing with a destructor lives
// in this frame (the image and the row pointers belong to the caller), so the jump skips
// none; a C++ exception never crosses libpng.
struct MemorySource {
  const unsigned char* bytes;
  std::size_t size, at;
};

void readFromMemory(png_structp png, png_bytep out, png_size_t count) {
  auto* source = static_cast<MemorySource*>(png_get_io_ptr(png));
  if (count > source->size - source->at) png_error(png, "file ends inside the image");
  std::memcpy(out, source->bytes + source->at, count);
  source->at += count;
}

// From file, or from memory where file is null; maxPixels caps width times height before the
// image is allocated.
bool decode(std::FILE* file, MemorySource* memory, std::size_t maxPixels, ReadState& state,
            Image& image, std::vector<png_bytep>& rows) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, onError, onWarning);
  if (png == nullptr) {
    std::snprintf(state.message, sizeof state.message, "out of memory");
    state.outOfMemory = true;
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    std::snprintf(state.message, sizeof state.message, "out of memory");
    state.outOfMemory = true;
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  if (file != nullptr)
    png_init_io(png, file);
  else
    png_set_read_fn(png, memory, readFromMemory);
  png_set_sig_bytes(png, 8);  // the caller has checked the signature
  png_set_user_limits(png, kMaxPngSide, kMaxPngSide);
  png_read_info(png, info);

  // Stored values as they are: no png_set_gamma, so gAMA and sRGB chunks change nothing.
  png_set_expand(png);  // palette to RGB, grey below 8 bits to 8, tRNS to alpha
  if (png_get_bit_depth(png, info) == 16) png_set_scale_16(png);
  png_set_gray_to_rgb(png);
  png_set_filler(png, 0xff, PNG_FILLER_AFTER);  // no-op when there is alpha already
  png_set_interlace_handling(png);
  png_read_update_info(png, info);

  const png_uint_32 width = png_get_image_width(png, info);
  const png_uint_32 height = png_get_image_height(png, info);
  if (png_get_rowbytes(png, info) != std::size_t(width) * 4) {
    std::snprintf(state.message, sizeof state.message, "unsupported pixel layout");
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  if (std::size_t(width) * height > maxPixels) {
    std::snprintf(state.message, sizeof state.message,
                  "%ux%u pixels, more than the %zu texels left", width, height, maxPixels);
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  image.width = int(width);
  image.height = int(height);
  try {
    image.rgba.resize(std::size_t(width) * height * 4);
    rows.resize(height);
  } catch (const std::bad_alloc&) {
    std::snprintf(state.message, sizeof state.message, "out of memory for %ux%u pixels", width,
                  height);
    state.outOfMemory = true;
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  for (png_uint_32 y = 0; y < height; ++y) rows[y] = image.rgba.data() + std::size_t(y) * width * 4;
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

using File = std::unique_ptr<std::FILE, decltype(&std::fclose)>;

// The file opened without blocking and checked on the descriptor, so a FIFO or a device is
// refused by name instead of blocking or reading without end; read past its PNG signature.
Expected<File> openPng(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    if (errno == ENOENT) return Error{ErrorKind::FileNotFound, path.string(), "no such file"};
    return Error{ErrorKind::FileUnreadable, path.string(), std::strerror(errno)};
  }
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    const std::string kind = describeFileType(info.st_mode);
    ::close(fd);
    return Error{ErrorKind::FileUnreadable, path.string(), "is " + kind + ", not a PNG file"};
  }
  File file(::fdopen(fd, "rb"), std::fclose);
  if (!file) {
    ::close(fd);
    return Error{ErrorKind::FileUnreadable, path.string(), std::strerror(errno)};
  }
  png_byte signature[8] = {};
  if (std::fread(signature, 1, sizeof signature, file.get()) != sizeof signature ||
      png_sig_cmp(signature, 0, sizeof signature) != 0)
    return Error{ErrorKind::FileUnreadable, path.string(), "not a PNG file"};
  return file;
}

}  // namespace

Expected<ImageSize> readPngSize(const std::filesystem::path& path) {
  auto file = openPng(path);
  if (!file) return file.error();
  // The first chunk is IHDR: its length (13), its type, then width and height, big-endian.
  unsigned char header[16] = {};
  if (std::fread(header, 1, sizeof header, file->get()) != sizeof header ||
      std::memcmp(header + 4, "IHDR", 4) != 0)
    return Error{ErrorKind::FileUnreadable, path.string(), "corrupt PNG: no IHDR chunk first"};
  const auto big = [&](int at) {
    return (std::uint32_t(header[at]) << 24) | (std::uint32_t(header[at + 1]) << 16) |
           (std::uint32_t(header[at + 2]) << 8) | std::uint32_t(header[at + 3]);
  };
  const std::uint32_t width = big(8), height = big(12);
  if (width == 0 || height == 0 || width > std::uint32_t(kMaxPngSide) ||
      height > std::uint32_t(kMaxPngSide))
    return Error{ErrorKind::FileUnreadable, path.string(),
                 "corrupt PNG: " + std::to_string(width) + "x" + std::to_string(height) +
                     " is not a size from 1 to " + std::to_string(kMaxPngSide) + " on a side"};
  return ImageSize{int(width), int(height)};
}

Expected<Image> readPng(const std::filesystem::path& path) {
  auto opened = openPng(path);
  if (!opened) return opened.error();
  File file = std::move(opened.value());

  ReadState state;
  Image image;
  std::vector<png_bytep> rows;
  if (!decode(file.get(), nullptr, SIZE_MAX, state, image, rows)) {
    std::string cause = state.message;
    if (state.outOfMemory)
      return Error{ErrorKind::OutOfMemory, path.string(),
                   "ran out of memory decoding (" + cause + ")"};
    const std::string warning = state.lastWarning;
    if (warning.find("exceeds user limit") != std::string::npos)
      cause = "larger than " + std::to_string(kMaxPngSide) + " pixels on a side";
    else if (!warning.empty() && cause == "Invalid IHDR data")
      cause += " (" + warning + ")";
    return Error{ErrorKind::FileUnreadable, path.string(), "corrupt PNG: " + cause};
  }
  return image;
}

Expected<Image> decodePngBytes(const unsigned char* bytes, std::size_t size,
                               std::size_t maxPixels) {
  if (size < 8 || png_sig_cmp(bytes, 0, 8) != 0)
    return Error{ErrorKind::BadScene, "", "not a PNG file"};
  MemorySource memory{bytes, size, 8};
  ReadState state;
  Image image;
  std::vector<png_bytep> rows;
  if (!decode(nullptr, &memory, maxPixels, state, image, rows)) {
    if (state.outOfMemory)
      return Error{ErrorKind::OutOfMemory, "", std::string("ran out of memory decoding a PNG")};
    std::string cause = state.message;
    if (std::string(state.lastWarning).find("exceeds user limit") != std::string::npos)
      cause = "larger than " + std::to_string(kMaxPngSide) + " pixels on a side";
    const bool tooLarge = cause.find("texels left") != std::string::npos ||
                          cause.find("pixels on a side") != std::string::npos;
    return Error{ErrorKind::BadScene, "", (tooLarge ? "" : "corrupt PNG: ") + cause};
  }
  return image;
}

}  // namespace illum
