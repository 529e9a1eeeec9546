// Procedural, texture-rich face images for the simulated object (fixed seed): random blobs,
// lines, boxes and rows of text-like glyphs, so ORB finds many corners (docs/method.md §4
// matching).
#pragma once

#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

#include <cstdint>

namespace handover::drivers {

struct TextureStyle {
  unsigned int width = 256;
  unsigned int height = 256;
  int blobs = 70;
  int lines = 40;
  int boxes = 25;
  int glyphRows = 7;
};

// Deterministic for a given seed and style.
vpImage<vpRGBa> makeProceduralTexture(std::uint32_t seed, const TextureStyle& style = {});

// A near-identical copy of `base` (the Figure 2 case): a slight colour shift and `marks` small
// extra blobs, drawn with `seed`.
vpImage<vpRGBa> perturbTexture(const vpImage<vpRGBa>& base, std::uint32_t seed, int marks = 6);

// Copy of the region [top, top + height) × [left, left + width) of `source`.
vpImage<vpRGBa> cropTexture(const vpImage<vpRGBa>& source, unsigned int top, unsigned int left,
                            unsigned int height, unsigned int width);

}  // namespace handover::drivers
