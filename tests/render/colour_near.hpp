#pragma once
// Colours compared as the render tests compare them: each channel within a tolerance
// (anti-aliased edges, blending).

#include <cstdlib>

#include "render/image.hpp"

namespace protean::test {

inline bool near(render::Rgba a, render::Rgba b, int tolerance = 40) {
  return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance && std::abs(a.b - b.b) <= tolerance;
}

}  // namespace protean::test
