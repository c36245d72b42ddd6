#include "render/image.hpp"

#include <png.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#include "sim/run/atomic_file.hpp"

namespace protean::render {

Rgba Image::at(int x, int y) const {
  const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 4;
  return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
}

void downsample_gl_rows(const std::uint8_t* gl_rgba, int width, int rows, int factor, Image& image, int first_row) {
  const int out_width = width / factor;
  const int out_rows = rows / factor;
  if (out_width != image.width || first_row < 0 || first_row + out_rows > image.height) {
    throw std::logic_error("downsample: strip does not fit the image");
  }
  std::uint8_t* out = image.rgba.data() + static_cast<std::size_t>(first_row) * out_width * 4;
  if (factor == 1) {
    // No averaging: only the flip from OpenGL's bottom-up rows.
    const std::size_t row = static_cast<std::size_t>(width) * 4;
    for (int y = 0; y < rows; ++y)
      std::memcpy(out + y * row, gl_rgba + static_cast<std::size_t>(rows - 1 - y) * row, row);
    return;
  }
  if (factor == 2) {
    // The common case (images and frames are drawn 2x), without the general loop's
    // divisions: the same rounding, (sum + 2) / 4.
    const std::size_t row = static_cast<std::size_t>(width) * 4;
    for (int y = 0; y < out_rows; ++y) {
      const std::uint8_t* a = gl_rgba + static_cast<std::size_t>(rows - 1 - 2 * y) * row;  // bottom-up rows
      const std::uint8_t* b = a - row;
      std::uint8_t* o = out + static_cast<std::size_t>(y) * out_width * 4;
      for (int x = 0; x < out_width; ++x, a += 8, b += 8, o += 4) {
        for (int c = 0; c < 4; ++c) o[c] = static_cast<std::uint8_t>((a[c] + a[c + 4] + b[c] + b[c + 4] + 2) >> 2);
      }
    }
    return;
  }
  const int samples = factor * factor;
  for (int y = 0; y < out_rows; ++y) {
    for (int x = 0; x < out_width; ++x) {
      int sum[4] = {0, 0, 0, 0};
      for (int dy = 0; dy < factor; ++dy) {
        // OpenGL rows run bottom-up; images top-down.
        const int source_y = rows - 1 - (y * factor + dy);
        for (int dx = 0; dx < factor; ++dx) {
          const std::size_t i = (static_cast<std::size_t>(source_y) * width + x * factor + dx) * 4;
          for (int c = 0; c < 4; ++c) sum[c] += gl_rgba[i + c];
        }
      }
      const std::size_t o = (static_cast<std::size_t>(y) * out_width + x) * 4;
      for (int c = 0; c < 4; ++c) out[o + c] = static_cast<std::uint8_t>((sum[c] + samples / 2) / samples);
    }
  }
}

Image downsample_gl_buffer(const std::uint8_t* gl_rgba, int width, int height, int factor) {
  Image image;
  image.width = width / factor;
  image.height = height / factor;
  image.rgba.resize(static_cast<std::size_t>(image.width) * image.height * 4);
  downsample_gl_rows(gl_rgba, width, image.height * factor, factor, image, 0);
  return image;
}

namespace {
void append_bytes(png_structp png, png_bytep data, png_size_t size) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), size);
}
void flush_nothing(png_structp) {}
}  // namespace

void write_png(const std::filesystem::path& path, const Image& image, int compression, bool opaque) {
  std::string bytes;
  bytes.reserve(image.rgba.size() / 4);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("cannot encode " + path.string() + " as PNG (libpng)");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("cannot encode " + path.string() + " as PNG (libpng)");
  }
  png_set_write_fn(png, &bytes, append_bytes, flush_nothing);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
               opaque ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);

  // One cheap row filter ("up": plots and frames repeat rows) and fast zlib: encoding is
  // what limits frame rates, not drawing.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_set_compression_level(png, compression);
  png_write_info(png, info);
  // An opaque image is written as RGB: libpng drops each pixel's alpha byte itself.
  if (opaque) png_set_filler(png, 0, PNG_FILLER_AFTER);
  for (int y = 0; y < image.height; ++y) {
    png_write_row(png, const_cast<png_bytep>(image.rgba.data() + static_cast<std::size_t>(y) * image.width * 4));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  sim::write_file_atomic(path, bytes);
}

Image read_png(const std::filesystem::path& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    throw std::runtime_error("cannot read " + path.string() + " as a PNG: " + png.message);
  }
  png.format = PNG_FORMAT_RGBA;
  Image image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.rgba.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr)) {
    const std::string message = png.message;
    png_image_free(&png);
    throw std::runtime_error("cannot decode " + path.string() + ": " + message);
  }
  return image;
}

Image tile_images(const std::vector<Image>& images, int columns) {
  Image out;
  if (images.empty() || columns < 1) return out;
  int cell_w = 0, cell_h = 0;
  for (const auto& image : images) {
    cell_w = std::max(cell_w, image.width);
    cell_h = std::max(cell_h, image.height);
  }
  const int rows = (static_cast<int>(images.size()) + columns - 1) / columns;
  out.width = cell_w * std::min(columns, static_cast<int>(images.size()));
  out.height = cell_h * rows;
  out.rgba.assign(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height) * 4, 255);
  for (std::size_t i = 0; i < images.size(); ++i) {
    const Image& image = images[i];
    const int x0 = static_cast<int>(i) % columns * cell_w, y0 = static_cast<int>(i) / columns * cell_h;
    for (int y = 0; y < image.height; ++y) {
      const auto* from = image.rgba.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) * 4;
      auto* to =
          out.rgba.data() +
          (static_cast<std::size_t>(y0 + y) * static_cast<std::size_t>(out.width) + static_cast<std::size_t>(x0)) * 4;
      std::copy(from, from + static_cast<std::size_t>(image.width) * 4, to);
    }
  }
  return out;
}

}  // namespace protean::render
