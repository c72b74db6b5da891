// A small SVG writer for plots: world coordinates mapped into a panel, polylines, dots,
// labels. Returns text; writing files is the caller's business.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace modus {

class SvgCanvas {
 public:
  SvgCanvas(double width, double height);
  // Maps world [x0, x1] x [y0, y1] into the panel at (left, top, w, h), same scale on both
  // axes (y up), centred.
  void set_view(double x0, double x1, double y0, double y1, double left, double top, double w, double h);
  void polyline(const std::vector<std::pair<double, double>>& points, const std::string& color, double width,
                double opacity = 1.0);
  void dot(double x, double y, double radius_px, const std::string& color);
  // Quadratic curve between two world points, bowed by `bow_px` pixels.
  void arc(double x0, double y0, double x1, double y1, double bow_px, const std::string& color, double width,
           double opacity);
  void text(double px, double py, const std::string& s, double size = 13, const std::string& color = "#223",
            const std::string& anchor = "start");
  void rect_px(double left, double top, double w, double h, const std::string& fill, const std::string& stroke);
  std::string str() const;

 private:
  std::pair<double, double> map(double x, double y) const;
  double width_, height_;
  double sx_ = 1, ox_ = 0, oy_ = 0;
  std::string body_;
};

// Escapes &, <, > and quotes for SVG text.
std::string svg_escape(const std::string& s);

}  // namespace modus
