// exporter/png_module.cpp — PNG copies of the SVG plots through librsvg: the plots are drawn once, as SVG
// (exporter/report.cpp), and rendered here, so the two formats cannot disagree. A module of its own, loaded by
// exporter/svg_to_png.cpp when a plot is rendered: librsvg and cairo bring about 40 libraries, and linking them into
// the program cost every start about 14 M instructions (callgrind), a sixth of a whole small `rodforge solve`.
#include <cairo.h>
#include <librsvg/rsvg.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace {

struct GObjectUnref {
  void operator()(void* p) const { g_object_unref(p); }
};
struct SurfaceDestroy {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct CairoDestroy {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

std::string render_png(const std::string& svg, double scale) {
  GError* error = nullptr;
  std::unique_ptr<RsvgHandle, GObjectUnref> handle(
      rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(svg.data()), svg.size(), &error));
  if (!handle) {
    const std::string why = error ? error->message : "unknown error";
    if (error) g_error_free(error);
    throw std::runtime_error("cannot read the SVG (librsvg: " + why + ")");
  }
  double w = 0, h = 0;
  if (!rsvg_handle_get_intrinsic_size_in_pixels(handle.get(), &w, &h) || !(w > 0) || !(h > 0))
    throw std::runtime_error("the SVG has no width and height in pixels");
  const int width = static_cast<int>(std::ceil(w * scale)), height = static_cast<int>(std::ceil(h * scale));
  std::unique_ptr<cairo_surface_t, SurfaceDestroy> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
  std::unique_ptr<cairo_t, CairoDestroy> cr(cairo_create(surface.get()));
  cairo_set_source_rgb(cr.get(), 1, 1, 1);  // opaque white: the plots have no background of their own
  cairo_paint(cr.get());
  const RsvgRectangle viewport{0, 0, static_cast<double>(width), static_cast<double>(height)};
  if (!rsvg_handle_render_document(handle.get(), cr.get(), &viewport, &error)) {
    const std::string why = error ? error->message : "unknown error";
    if (error) g_error_free(error);
    throw std::runtime_error("cannot render the SVG (librsvg: " + why + ")");
  }
  std::string png;
  cairo_surface_flush(surface.get());
  if (cairo_surface_write_to_png_stream(surface.get(), append_bytes, &png) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cannot encode the PNG (cairo)");
  return png;
}

}  // namespace

// The module's entry point (exporter/svg_to_png.cpp): false with the reason in *error when the SVG cannot be
// rendered.
extern "C" __attribute__((visibility("default"))) bool rf_exporter_svg_to_png_v1(const std::string* svg, double scale,
                                                                                 std::string* png, std::string* error) {
  try {
    *png = render_png(*svg, scale);
    return true;
  } catch (const std::exception& e) {
    *error = e.what();
    return false;
  }
}
