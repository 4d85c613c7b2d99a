// SPDX-License-Identifier: MIT
//
// Words drawn into an image with a 5x7 pixel font, for what an image must say about itself
// (the heat scale of a diff image, the panels of a composite). Lowercase letters, digits and
// ". - : =" only; anything else is a space.
#pragma once

#include "image/colormap.h"

#include <string_view>

namespace illum {

// Each glyph cell is 6x8 pixels times `scale`; the text is clipped to the image.
void drawLabel(Image& image, int x, int y, std::string_view text, Rgb8 colour, int scale = 1);

int labelWidth(std::string_view text, int scale = 1);
inline constexpr int kLabelHeight = 8;  // one line at scale 1, descenders included

}  // namespace illum
