#include "plot/png.h"

#include "core/config.h"

#include <cairo.h>

#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "plot/atomic_file.h"

namespace swarmnav::plot {

void WriteRgbPng(const std::string& path, int width, int height, const uint8_t* rgb) {
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(s);
    throw std::runtime_error("cannot allocate a " + std::to_string(width) + "x" + std::to_string(height) +
                             " image for " + path);
  }
  cairo_surface_flush(s);
  unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < height; ++y) {
    auto* row = reinterpret_cast<uint32_t*>(data + static_cast<size_t>(y) * stride);
    const uint8_t* src = rgb + static_cast<size_t>(y) * width * 3;
    for (int x = 0; x < width; ++x)
      row[x] = 0xFF000000u | (uint32_t{src[3 * x]} << 16) | (uint32_t{src[3 * x + 1]} << 8) | src[3 * x + 2];
  }
  cairo_surface_mark_dirty(s);
  const std::string tmp = TempPathFor(path);
  const cairo_status_t st = cairo_surface_write_to_png(s, tmp.c_str());
  cairo_surface_destroy(s);
  if (st != CAIRO_STATUS_SUCCESS) {
    std::remove(tmp.c_str());
    throw InputError(path + ": cannot write the PNG (" + std::string(cairo_status_to_string(st)) + ")");
  }
  CommitTempFile(tmp, path);
}

}  // namespace swarmnav::plot
