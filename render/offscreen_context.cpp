#include "render/offscreen_context.hpp"

#include <sys/mman.h>

#include <stdexcept>
#include <string>

#include "render/gl_api.hpp"

namespace protean::render {

OffscreenContext::OffscreenContext(int width_px, int height_px, bool depth) : width_(width_px), height_(height_px) {
  if (width_px <= 0 || height_px <= 0 || width_px > 16384 || height_px > 16384) {
    throw std::runtime_error("OSMesa: image size " + std::to_string(width_px) + " x " + std::to_string(height_px) +
                             " outside 1 to 16384 pixels");
  }
  // Big image buffers on huge pages where the kernel offers them: first touching tens of
  // megabytes page by page is a large share of drawing one image.
  const std::size_t bytes = static_cast<std::size_t>(width_px) * height_px * 4;
  void* memory = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (memory == MAP_FAILED)
    throw std::runtime_error("OSMesa: cannot allocate a " + std::to_string(bytes) + "-byte image");
  madvise(memory, bytes, MADV_HUGEPAGE);
  pixels_ = std::unique_ptr<std::uint8_t[], Release>(static_cast<std::uint8_t*>(memory), Release{bytes});
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            depth ? 24 : 0,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_COMPAT_PROFILE,
                            0};
  OSMesaContext context = gl::api().CreateContextAttribs(attributes, nullptr);
  if (context == nullptr) throw std::runtime_error("OSMesa: cannot create a rendering context");
  context_ = context;
  if (!gl::api().MakeCurrent(context, pixels_.get(), GL_UNSIGNED_BYTE, width_px, height_px)) {
    gl::api().DestroyContext(context);
    throw std::runtime_error("OSMesa: cannot make the context current");
  }
}

void OffscreenContext::Release::operator()(std::uint8_t* p) const { munmap(p, bytes); }

OffscreenContext::~OffscreenContext() {
  if (context_ != nullptr) gl::api().DestroyContext(static_cast<OSMesaContext>(context_));
}

}  // namespace protean::render
