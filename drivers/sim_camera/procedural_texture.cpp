// Drawing of the procedural textures (no image files: generated from a seed at run time).
#include "drivers/sim_camera/procedural_texture.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace handover::drivers {

namespace {

using Rng = std::mt19937;

unsigned char channel(Rng& rng) {
  return static_cast<unsigned char>(rng() % 256);
}

vpRGBa randomColor(Rng& rng) {
  return vpRGBa(channel(rng), channel(rng), channel(rng), 255);
}

void putPixel(vpImage<vpRGBa>& img, int i, int j, const vpRGBa& c) {
  if (i < 0 || j < 0 || i >= static_cast<int>(img.getHeight()) ||
      j >= static_cast<int>(img.getWidth())) {
    return;
  }
  img[static_cast<unsigned>(i)][static_cast<unsigned>(j)] = c;
}

void disc(vpImage<vpRGBa>& img, int ci, int cj, int r, const vpRGBa& c) {
  for (int di = -r; di <= r; ++di) {
    for (int dj = -r; dj <= r; ++dj) {
      if (di * di + dj * dj <= r * r) putPixel(img, ci + di, cj + dj, c);
    }
  }
}

void box(vpImage<vpRGBa>& img, int i0, int j0, int h, int w, const vpRGBa& c) {
  for (int i = i0; i < i0 + h; ++i) {
    for (int j = j0; j < j0 + w; ++j) putPixel(img, i, j, c);
  }
}

void line(vpImage<vpRGBa>& img, int i0, int j0, int i1, int j1, int thickness, const vpRGBa& c) {
  const int steps = std::max(std::abs(i1 - i0), std::abs(j1 - j0)) + 1;
  for (int s = 0; s <= steps; ++s) {
    const double a = static_cast<double>(s) / steps;
    const int i = static_cast<int>(std::lround(i0 + a * (i1 - i0)));
    const int j = static_cast<int>(std::lround(j0 + a * (j1 - j0)));
    box(img, i - thickness / 2, j - thickness / 2, thickness, thickness, c);
  }
}

// A 5×7 random "letter": a few strokes on a grid, like printed text at a distance.
void glyph(vpImage<vpRGBa>& img, int i0, int j0, int cell, Rng& rng, const vpRGBa& c) {
  const std::uint32_t bits = rng();
  for (int r = 0; r < 7; ++r) {
    for (int k = 0; k < 5; ++k) {
      if ((bits >> ((r * 5 + k) % 32)) & 1u) box(img, i0 + r * cell, j0 + k * cell, cell, cell, c);
    }
  }
}

}  // namespace

vpImage<vpRGBa> makeProceduralTexture(std::uint32_t seed, const TextureStyle& style) {
  Rng rng(seed);
  const int h = static_cast<int>(style.height);
  const int w = static_cast<int>(style.width);
  vpImage<vpRGBa> img(style.height, style.width, vpRGBa(235, 230, 220, 255));
  std::uniform_int_distribution<int> ri(0, h - 1);
  std::uniform_int_distribution<int> rj(0, w - 1);
  for (int k = 0; k < style.boxes; ++k) {
    box(img, ri(rng), rj(rng), 6 + static_cast<int>(rng() % 30), 6 + static_cast<int>(rng() % 30),
        randomColor(rng));
  }
  for (int k = 0; k < style.blobs; ++k) {
    disc(img, ri(rng), rj(rng), 3 + static_cast<int>(rng() % 14), randomColor(rng));
  }
  for (int k = 0; k < style.lines; ++k) {
    line(img, ri(rng), rj(rng), ri(rng), rj(rng), 1 + static_cast<int>(rng() % 3),
         randomColor(rng));
  }
  const vpRGBa ink(20, 20, 30, 255);
  for (int row = 0; row < style.glyphRows; ++row) {
    const int i0 = ri(rng);
    const int cell = 1 + static_cast<int>(rng() % 2);
    int j = static_cast<int>(rng() % 40);
    const int count = 4 + static_cast<int>(rng() % 8);
    for (int g = 0; g < count && j + 5 * cell < w; ++g) {
      glyph(img, i0, j, cell, rng, ink);
      j += 6 * cell + static_cast<int>(rng() % 3);
    }
  }
  return img;
}

vpImage<vpRGBa> perturbTexture(const vpImage<vpRGBa>& base, std::uint32_t seed, int marks) {
  Rng rng(seed);
  vpImage<vpRGBa> img = base;
  const int shift = 6;  // slight print/lighting difference
  for (unsigned int i = 0; i < img.getHeight(); ++i) {
    for (unsigned int j = 0; j < img.getWidth(); ++j) {
      vpRGBa& p = img[i][j];
      p.R = static_cast<unsigned char>(std::clamp(p.R + shift, 0, 255));
      p.B = static_cast<unsigned char>(std::clamp(p.B - shift, 0, 255));
    }
  }
  const int h = static_cast<int>(img.getHeight());
  const int w = static_cast<int>(img.getWidth());
  for (int k = 0; k < marks; ++k) {
    disc(img, static_cast<int>(rng() % h), static_cast<int>(rng() % w),
         2 + static_cast<int>(rng() % 5), randomColor(rng));
  }
  return img;
}

vpImage<vpRGBa> cropTexture(const vpImage<vpRGBa>& source, unsigned int top, unsigned int left,
                            unsigned int height, unsigned int width) {
  vpImage<vpRGBa> img(height, width);
  for (unsigned int i = 0; i < height; ++i) {
    for (unsigned int j = 0; j < width; ++j) {
      img[i][j] = source[std::min(top + i, source.getHeight() - 1)]
                        [std::min(left + j, source.getWidth() - 1)];
    }
  }
  return img;
}

}  // namespace handover::drivers
