#include "render/font.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#define STB_TRUETYPE_IMPLEMENTATION
#include <stb_truetype.h>

namespace protean::render {

namespace {

/// The code points of UTF-8 `text` (a malformed byte reads as '?').
std::vector<int> code_points(std::string_view text) {
  std::vector<int> out;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    int length = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
    if (length == 0 || i + static_cast<std::size_t>(length) > text.size()) {
      out.push_back('?');
      ++i;
      continue;
    }
    int code = length == 1 ? c : c & (0x7f >> length);
    for (int k = 1; k < length; ++k) code = (code << 6) | (static_cast<unsigned char>(text[i + k]) & 0x3f);
    out.push_back(code);
    i += static_cast<std::size_t>(length);
  }
  return out;
}

}  // namespace

const Font& Font::sans() {
  static const Font font([] {
    std::ifstream in(PROTEAN_FONT_FILE, std::ios::binary);
    if (!in)
      throw std::runtime_error(std::string("cannot read the font ") + PROTEAN_FONT_FILE +
                               " (Debian: fonts-dejavu-core)");
    return std::vector<unsigned char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }());
  return font;
}

Font::Font(std::vector<unsigned char> ttf) : ttf_(std::move(ttf)), info_(new stbtt_fontinfo) {
  if (!stbtt_InitFont(info_, ttf_.data(), stbtt_GetFontOffsetForIndex(ttf_.data(), 0))) {
    delete info_;
    throw std::runtime_error("not a TrueType font");
  }
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  if (stbtt_GetCodepointBox(info_, 'H', &x0, &y0, &x1, &y1)) {
    cap_height_em_ = static_cast<double>(y1) * stbtt_ScaleForMappingEmToPixels(info_, 1.0f);  // font units to ems
  }
}

Font::~Font() { delete info_; }

double Font::width_px(std::string_view text, double em_px) const {
  const float scale = stbtt_ScaleForMappingEmToPixels(info_, static_cast<float>(em_px));
  const std::vector<int> codes = code_points(text);
  double width = 0.0;
  for (std::size_t i = 0; i < codes.size(); ++i) {
    int advance = 0, bearing = 0;
    stbtt_GetCodepointHMetrics(info_, codes[i], &advance, &bearing);
    width += scale * advance;
    if (i + 1 < codes.size()) width += scale * stbtt_GetCodepointKernAdvance(info_, codes[i], codes[i + 1]);
  }
  return width;
}

void Font::draw(Image& image, double x_px, double baseline_px, std::string_view text, Rgba colour, double em_px) const {
  const float scale = stbtt_ScaleForMappingEmToPixels(info_, static_cast<float>(em_px));
  const std::vector<int> codes = code_points(text);
  const int baseline = static_cast<int>(std::floor(baseline_px));
  const float shift_y = static_cast<float>(baseline_px - baseline);
  double pen = x_px;
  std::vector<unsigned char> coverage;
  for (std::size_t i = 0; i < codes.size(); ++i) {
    const int left = static_cast<int>(std::floor(pen));
    const float shift_x = static_cast<float>(pen - left);
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    stbtt_GetCodepointBitmapBoxSubpixel(info_, codes[i], scale, scale, shift_x, shift_y, &x0, &y0, &x1, &y1);
    const int w = x1 - x0, h = y1 - y0;
    if (w > 0 && h > 0) {
      coverage.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
      stbtt_MakeCodepointBitmapSubpixel(info_, coverage.data(), w, h, w, scale, scale, shift_x, shift_y, codes[i]);
      for (int y = 0; y < h; ++y) {
        const int py = baseline + y0 + y;
        if (py < 0 || py >= image.height) continue;
        for (int x = 0; x < w; ++x) {
          const int px = left + x0 + x;
          if (px < 0 || px >= image.width) continue;
          const double a = coverage[static_cast<std::size_t>(y * w + x)] / 255.0 * colour.a / 255.0;
          if (a <= 0.0) continue;
          std::uint8_t* p = &image.rgba[(static_cast<std::size_t>(py) * static_cast<std::size_t>(image.width) +
                                         static_cast<std::size_t>(px)) *
                                        4];
          p[0] = static_cast<std::uint8_t>(std::lround(p[0] + a * (colour.r - p[0])));
          p[1] = static_cast<std::uint8_t>(std::lround(p[1] + a * (colour.g - p[1])));
          p[2] = static_cast<std::uint8_t>(std::lround(p[2] + a * (colour.b - p[2])));
          p[3] = static_cast<std::uint8_t>(std::max<int>(p[3], static_cast<int>(std::lround(255 * a))));
        }
      }
    }
    int advance = 0, bearing = 0;
    stbtt_GetCodepointHMetrics(info_, codes[i], &advance, &bearing);
    pen += scale * advance;
    if (i + 1 < codes.size()) pen += scale * stbtt_GetCodepointKernAdvance(info_, codes[i], codes[i + 1]);
  }
}

}  // namespace protean::render
