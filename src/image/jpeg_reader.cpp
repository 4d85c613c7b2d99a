// SPDX-License-Identifier: MIT
#include "image/png.h"

#include <cstdio>
// jpeglib.h needs FILE and size_t declared first.
#include <jpeglib.h>
// After jpeglib.h, which it needs: the message codes.
#include <jerror.h>

#include <csetjmp>
#include <cstring>
#include <new>

namespace illum {
namespace {

struct ErrorState {
  jpeg_error_mgr manager;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX] = "";
};

// libjpeg's default error_exit calls exit(): here it jumps back to decode() instead.
void onError(j_common_ptr info) {
  auto* state = reinterpret_cast<ErrorState*>(info->err);
  info->err->format_message(info, state->message);
  std::longjmp(state->jump, 1);
}

// Warnings of a corrupt but readable file pass (extraneous bytes between markers are common in
// files from cameras); data that ends before the image does is an error: libjpeg would fill
// the rest with grey and say nothing, where a PNG cut the same way is refused.
void onMessage(j_common_ptr info, int level) {
  if (level >= 0 || info->err->msg_code != JWRN_JPEG_EOF) return;
  auto* state = reinterpret_cast<ErrorState*>(info->err);
  std::snprintf(state->message, sizeof state->message,
                "cut short: the data ends before the image does");
  std::longjmp(state->jump, 1);
}

// Nothing with a destructor lives in this frame: the longjmp skips none (the image and the row
// belong to the caller).
bool decode(const unsigned char* bytes, std::size_t size, std::size_t maxPixels, ErrorState& state,
            Image& image, bool& tooLarge, bool& unsupported) {
  jpeg_decompress_struct info;
  info.err = jpeg_std_error(&state.manager);
  state.manager.error_exit = onError;
  state.manager.emit_message = onMessage;
  if (setjmp(state.jump)) {
    jpeg_destroy_decompress(&info);
    return false;
  }
  jpeg_create_decompress(&info);
  jpeg_mem_src(&info, bytes, static_cast<unsigned long>(size));
  jpeg_read_header(&info, TRUE);
  if (std::size_t(info.image_width) * info.image_height > maxPixels) {
    std::snprintf(state.message, sizeof state.message,
                  "%ux%u pixels, more than the %zu texels left", info.image_width,
                  info.image_height, maxPixels);
    tooLarge = true;
    jpeg_destroy_decompress(&info);
    return false;
  }
  if (info.image_width > JDIMENSION(kMaxPngSide) || info.image_height > JDIMENSION(kMaxPngSide)) {
    std::snprintf(state.message, sizeof state.message, "larger than %d pixels on a side",
                  kMaxPngSide);
    tooLarge = true;
    jpeg_destroy_decompress(&info);
    return false;
  }
  if (info.jpeg_color_space == JCS_CMYK || info.jpeg_color_space == JCS_YCCK) {
    std::snprintf(state.message, sizeof state.message,
                  "a CMYK JPEG, which illum does not decode (glTF's textures are RGB or grey: "
                  "save it as RGB)");
    unsupported = true;
    jpeg_destroy_decompress(&info);
    return false;
  }
  info.out_color_space = JCS_EXT_RGBA;  // grey and RGB expand to RGBA
  jpeg_start_decompress(&info);
  image.width = int(info.output_width);
  image.height = int(info.output_height);
  try {
    image.rgba.resize(std::size_t(image.width) * image.height * 4);
  } catch (const std::bad_alloc&) {
    jpeg_destroy_decompress(&info);  // its pools may hold a progressive file's coefficients
    throw;
  }
  while (info.output_scanline < info.output_height) {
    JSAMPROW row = image.rgba.data() + std::size_t(info.output_scanline) * image.width * 4;
    jpeg_read_scanlines(&info, &row, 1);
  }
  jpeg_finish_decompress(&info);
  jpeg_destroy_decompress(&info);
  return true;
}

}  // namespace

Expected<Image> decodeJpegBytes(const unsigned char* bytes, std::size_t size,
                                std::size_t maxPixels) {
  if (size < 3 || bytes[0] != 0xff || bytes[1] != 0xd8 || bytes[2] != 0xff)
    return Error{ErrorKind::BadScene, "", "not a JPEG file"};
  ErrorState state;
  Image image;
  bool tooLarge = false, unsupported = false;
  try {
    if (!decode(bytes, size, maxPixels, state, image, tooLarge, unsupported))
      return Error{ErrorKind::BadScene, "",
                   (tooLarge || unsupported ? std::string() : std::string("corrupt JPEG: ")) +
                       state.message};
  } catch (const std::bad_alloc&) {
    return Error{ErrorKind::OutOfMemory, "", "ran out of memory decoding a JPEG"};
  }
  return image;
}

}  // namespace illum
