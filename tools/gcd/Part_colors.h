// The colour of a part, the same in the coloured PLY, the glTF file and the viewer.

#ifndef GCD_TOOL_PART_COLORS_H
#define GCD_TOOL_PART_COLORS_H

#include <array>
#include <cmath>
#include <cstddef>

namespace gcd_tool {

// sRGB bytes; golden-ratio hues, so that neighbouring ids get distant colours
inline std::array<unsigned char, 3> part_color(std::size_t part)
{
  const double h = std::fmod(0.1 + 0.618033988749895 * double(part), 1.) * 6.;
  const double x = 1. - std::abs(std::fmod(h, 2.) - 1.);
  double r = 0, g = 0, b = 0;
  if (h < 1) { r = 1; g = x; } else if (h < 2) { r = x; g = 1; } else if (h < 3) { g = 1; b = x; }
  else if (h < 4) { g = x; b = 1; } else if (h < 5) { r = x; b = 1; } else { r = 1; b = x; }
  const auto channel = [](double c) { return static_cast<unsigned char>(40 + 215 * c); };
  return {channel(r), channel(g), channel(b)};
}

// glTF's base colour is linear: the sRGB byte through the sRGB transfer function
inline double linear_channel(unsigned char srgb)
{
  const double c = srgb / 255.;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

}  // namespace gcd_tool

#endif  // GCD_TOOL_PART_COLORS_H
