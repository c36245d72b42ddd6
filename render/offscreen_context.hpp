#pragma once
// An OpenGL context with no display: Mesa's OSMesa (software rasteriser, llvmpipe)
// drawing into our own buffer. Kept behind this small class so an EGL backend can
// replace it (OSMesa is gone from Mesa 25.1 on).

#include <cstdint>
#include <memory>
#include <vector>

namespace protean::render {

class OffscreenContext {
 public:
  /// Creates a context (with a depth buffer when `depth`) and makes it current on this
  /// thread, drawing into a width x height RGBA buffer. Throws std::runtime_error when
  /// OSMesa fails.
  OffscreenContext(int width_px, int height_px, bool depth = true);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  /// RGBA pixels, bottom row first (OpenGL's order); valid after glFinish().
  const std::uint8_t* pixels() const { return pixels_.get(); }
  std::size_t size_bytes() const { return static_cast<std::size_t>(width_) * height_ * 4; }

 private:
  int width_;
  int height_;
  struct Release {
    std::size_t bytes;
    void operator()(std::uint8_t* p) const;
  };
  std::unique_ptr<std::uint8_t[], Release> pixels_{nullptr, Release{0}};  ///< not zero-filled: every frame clears it
  void* context_ = nullptr;
};

}  // namespace protean::render
