#include "render/cairo_output.h"

#include <cairo-svg.h>

#include <stdexcept>

namespace sg {

namespace {

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void check(cairo_status_t status, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("cairo: ") + what + ": " + cairo_status_to_string(status));
}

void draw_on(cairo_surface_t* surface, int width, int height, const CairoDrawing& draw) {
  cairo_t* cr = cairo_create(surface);
  draw(cr, width, height);
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  check(status, "drawing");
}

}  // namespace

void cairo_measure(const std::function<void(cairo_t* cr)>& measure) {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
  try {
    check(cairo_surface_status(surface), "image surface");
    draw_on(surface, 1, 1, [&](cairo_t* cr, double, double) { measure(cr); });
  } catch (...) {
    cairo_surface_destroy(surface);
    throw;
  }
  cairo_surface_destroy(surface);
}

std::string cairo_png(int width, int height, const CairoDrawing& draw) {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
  std::string out;
  try {
    check(cairo_surface_status(surface), "image surface");
    draw_on(surface, width, height, draw);
    check(cairo_surface_write_to_png_stream(surface, append_to_string, &out), "PNG");
  } catch (...) {
    cairo_surface_destroy(surface);
    throw;
  }
  cairo_surface_destroy(surface);
  return out;
}

std::string cairo_svg(int width, int height, const CairoDrawing& draw) {
  std::string out;
  cairo_surface_t* surface =
      cairo_svg_surface_create_for_stream(append_to_string, &out, width, height);
  try {
    check(cairo_surface_status(surface), "SVG surface");
    draw_on(surface, width, height, draw);
    cairo_surface_finish(surface);  // flushes the document into out
    check(cairo_surface_status(surface), "SVG");
  } catch (...) {
    cairo_surface_destroy(surface);
    throw;
  }
  cairo_surface_destroy(surface);
  return out;
}

}  // namespace sg
