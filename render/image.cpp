#include "render/image.hpp"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb_image_write.h>

#include <stdexcept>

#include "sim/run/atomic_file.hpp"

namespace protean::render {

Rgba Image::at(int x, int y) const {
  const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 4;
  return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
}

Image downsample_gl_buffer(const std::vector<std::uint8_t>& gl_rgba, int width, int height, int factor) {
  Image image;
  image.width = width / factor;
  image.height = height / factor;
  image.rgba.resize(static_cast<std::size_t>(image.width) * image.height * 4);
  const int samples = factor * factor;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      int sum[4] = {0, 0, 0, 0};
      for (int dy = 0; dy < factor; ++dy) {
        // OpenGL rows run bottom-up; images top-down.
        const int source_y = height - 1 - (y * factor + dy);
        for (int dx = 0; dx < factor; ++dx) {
          const std::size_t i = (static_cast<std::size_t>(source_y) * width + x * factor + dx) * 4;
          for (int c = 0; c < 4; ++c) sum[c] += gl_rgba[i + c];
        }
      }
      const std::size_t o = (static_cast<std::size_t>(y) * image.width + x) * 4;
      for (int c = 0; c < 4; ++c) image.rgba[o + c] = static_cast<std::uint8_t>((sum[c] + samples / 2) / samples);
    }
  }
  return image;
}

namespace {
void append_bytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}
}  // namespace

void write_png(const std::filesystem::path& path, const Image& image, int compression) {
  stbi_write_png_compression_level = compression;
  // stb tries all five row filters per row unless told one; "up" suits plots (long runs
  // of equal rows) and costs a fifth.
  stbi_write_force_png_filter = 2;
  std::string bytes;
  if (!stbi_write_png_to_func(append_bytes, &bytes, image.width, image.height, 4, image.rgba.data(), image.width * 4)) {
    throw std::runtime_error("cannot encode " + path.string() + " as PNG");
  }
  sim::write_file_atomic(path, bytes);
}

}  // namespace protean::render
