#include "render/offscreen_context.hpp"

#include <GL/osmesa.h>

#include <stdexcept>
#include <string>

namespace protean::render {

OffscreenContext::OffscreenContext(int width_px, int height_px, bool depth)
    : width_(width_px), height_(height_px) {
  if (width_px <= 0 || height_px <= 0 || width_px > 16384 || height_px > 16384) {
    throw std::runtime_error("OSMesa: image size " + std::to_string(width_px) + " x " + std::to_string(height_px) +
                             " outside 1 to 16384 pixels");
  }
  pixels_.reset(new std::uint8_t[static_cast<std::size_t>(width_px) * height_px * 4]);
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, depth ? 24 : 0, OSMESA_STENCIL_BITS, 0,
                            OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context == nullptr) throw std::runtime_error("OSMesa: cannot create a rendering context");
  context_ = context;
  if (!OSMesaMakeCurrent(context, pixels_.get(), GL_UNSIGNED_BYTE, width_px, height_px)) {
    OSMesaDestroyContext(context);
    throw std::runtime_error("OSMesa: cannot make the context current");
  }
}

OffscreenContext::~OffscreenContext() {
  if (context_ != nullptr) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

}  // namespace protean::render
