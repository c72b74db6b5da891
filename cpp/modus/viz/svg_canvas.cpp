#include "modus/viz/svg_canvas.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace modus {
namespace {

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

}  // namespace

std::string svg_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

SvgCanvas::SvgCanvas(double width, double height) : width_(width), height_(height) {}

void SvgCanvas::set_view(double x0, double x1, double y0, double y1, double left, double top, double w, double h) {
  const double dx = std::max(x1 - x0, 1e-9), dy = std::max(y1 - y0, 1e-9);
  sx_ = std::min(w / dx, h / dy);
  ox_ = left + 0.5 * (w - sx_ * dx) - sx_ * x0;
  oy_ = top + 0.5 * (h - sx_ * dy) + sx_ * y1;
}

std::pair<double, double> SvgCanvas::map(double x, double y) const { return {ox_ + sx_ * x, oy_ - sx_ * y}; }

void SvgCanvas::polyline(const std::vector<std::pair<double, double>>& points, const std::string& color, double width,
                         double opacity) {
  if (points.empty()) return;
  body_ += "<polyline fill=\"none\" stroke=\"" + color + "\" stroke-width=\"" + num(width) + "\" stroke-opacity=\"" +
           num(opacity) + "\" stroke-linejoin=\"round\" points=\"";
  for (const auto& [x, y] : points) {
    const auto [px, py] = map(x, y);
    body_ += num(px) + "," + num(py) + " ";
  }
  body_ += "\"/>\n";
}

void SvgCanvas::dot(double x, double y, double r, const std::string& color) {
  const auto [px, py] = map(x, y);
  body_ += "<circle cx=\"" + num(px) + "\" cy=\"" + num(py) + "\" r=\"" + num(r) + "\" fill=\"" + color + "\"/>\n";
}

void SvgCanvas::arc(double x0, double y0, double x1, double y1, double bow, const std::string& color, double width,
                    double opacity) {
  const auto [ax, ay] = map(x0, y0);
  const auto [bx, by] = map(x1, y1);
  const double mx = 0.5 * (ax + bx), my = 0.5 * (ay + by);
  const double dx = bx - ax, dy = by - ay, len = std::max(1e-9, std::sqrt(dx * dx + dy * dy));
  const double cx = mx - dy / len * bow, cy = my + dx / len * bow;
  body_ += "<path fill=\"none\" stroke=\"" + color + "\" stroke-width=\"" + num(width) + "\" stroke-opacity=\"" +
           num(opacity) + "\" d=\"M" + num(ax) + "," + num(ay) + " Q" + num(cx) + "," + num(cy) + " " + num(bx) + "," +
           num(by) + "\"/>\n";
}

void SvgCanvas::text(double px, double py, const std::string& s, double size, const std::string& color,
                     const std::string& anchor) {
  body_ += "<text x=\"" + num(px) + "\" y=\"" + num(py) + "\" font-size=\"" + num(size) + "\" fill=\"" + color +
           "\" text-anchor=\"" + anchor + "\" font-family=\"sans-serif\">" + svg_escape(s) + "</text>\n";
}

void SvgCanvas::rect_px(double left, double top, double w, double h, const std::string& fill,
                        const std::string& stroke) {
  body_ += "<rect x=\"" + num(left) + "\" y=\"" + num(top) + "\" width=\"" + num(w) + "\" height=\"" + num(h) +
           "\" fill=\"" + fill + "\" stroke=\"" + stroke + "\"/>\n";
}

std::string SvgCanvas::str() const {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(width_) + "\" height=\"" + num(height_) +
         "\" viewBox=\"0 0 " + num(width_) + " " + num(height_) +
         "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n" + body_ + "</svg>\n";
}

}  // namespace modus
