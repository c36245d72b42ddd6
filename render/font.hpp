#pragma once
// Text in images: DejaVu Sans (Debian's fonts-dejavu-core), rasterised with stb_truetype,
// anti-aliased, blended into an image at its final resolution.

#include <string_view>
#include <vector>

#include "render/image.hpp"

struct stbtt_fontinfo;

namespace protean::render {

class Font {
 public:
  /// DejaVu Sans, read once per process (the file CMake found at configure time).
  /// Throws std::runtime_error if the file cannot be read.
  static const Font& sans();

  explicit Font(std::vector<unsigned char> ttf);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  /// The advance width of `text` (UTF-8) at an em of `em_px` pixels, kerning included.
  double width_px(std::string_view text, double em_px) const;
  /// The height of a capital letter above the baseline.
  double cap_height_px(double em_px) const { return cap_height_em_ * em_px; }
  /// Blends `text` into `image` with its baseline's left end at (x_px, baseline_px).
  void draw(Image& image, double x_px, double baseline_px, std::string_view text, Rgba colour, double em_px) const;

 private:
  std::vector<unsigned char> ttf_;
  stbtt_fontinfo* info_;
  double cap_height_em_ = 0.73;
};

}  // namespace protean::render
