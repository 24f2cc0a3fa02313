#include "shellfrag/imaging/overlay.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "cv_image.hpp"
#include "shellfrag/core/errors.hpp"

namespace shellfrag::imaging {

Rgb fragment_colour(std::int64_t label) {
  // Hue from the golden-ratio sequence within yellow..cyan (45..195 degrees), well away from
  // the red of dust and the blue of excluded objects; brightness alternates between labels.
  const double hue = 45.0 + std::fmod(static_cast<double>(label) * 0.6180339887498949, 1.0) * 150.0;
  const double value = label % 2 == 0 ? 150 : 225;
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(hue / 2.0, 210, value));
  cv::Mat rgb;
  cv::cvtColor(hsv, rgb, cv::COLOR_HSV2RGB);
  const auto p = rgb.at<cv::Vec3b>(0, 0);
  return {p[0], p[1], p[2]};
}

void write_overlay(const GreyImage& image, const ImageScan& scan, const std::filesystem::path& path) {
  const std::size_t n = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  if (scan.labels.size() != n) throw InputError(path.string() + ": overlay needs the scan's label image");
  cv::Mat grey8;
  as_mat(image).convertTo(grey8, CV_8U, 255.0 / ((1 << image.bit_depth) - 1));
  cv::Mat out;
  cv::cvtColor(grey8, out, cv::COLOR_GRAY2BGR);
  std::vector<cv::Vec3b> colour(scan.objects.size() + 1);
  for (const ImageObject& o : scan.objects) {
    const Rgb c = o.kind == ObjectKind::dust     ? dust_colour
                  : o.kind == ObjectKind::border ? border_colour
                                                 : fragment_colour(o.label);
    colour[static_cast<std::size_t>(o.label)] = {c.b, c.g, c.r};
  }
  // Object pixels: 65% colour, 35% scan, so that texture stays visible.
  for (int y = 0; y < out.rows; ++y) {
    auto* row = out.ptr<cv::Vec3b>(y);
    const std::int32_t* l = scan.labels.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(out.cols);
    for (int x = 0; x < out.cols; ++x) {
      if (l[x] == 0) continue;
      const cv::Vec3b c = colour[static_cast<std::size_t>(l[x])];
      for (int k = 0; k < 3; ++k) row[x][k] = static_cast<unsigned char>((65 * c[k] + 35 * row[x][k]) / 100);
    }
  }
  const double scale = std::clamp(std::min(image.width, image.height) / 1500.0, 0.35, 1.5);
  const int thick = std::max(1, static_cast<int>(scale * 2));
  // Dust specks are a few pixels: a red ring around each (a gap of `ring_gap` px outside the
  // speck's disc of equal area) makes them visible on a full page.
  const int ring_gap = std::max(3, static_cast<int>(4 * scale));
  const cv::Scalar dust_bgr(dust_colour.b, dust_colour.g, dust_colour.r);
  for (const ImageObject& o : scan.objects) {
    if (o.kind != ObjectKind::dust) continue;
    const int radius = static_cast<int>(std::ceil(o.eq_diameter_px / 2)) + ring_gap;
    cv::circle(out, {static_cast<int>(std::lround(o.cx)), static_cast<int>(std::lround(o.cy))}, radius, dust_bgr, thick,
               cv::LINE_8);
  }
  for (const ImageObject& o : scan.objects) {
    if (o.kind != ObjectKind::fragment) continue;
    const std::string text = std::to_string(o.label);
    int base = 0;
    const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, thick, &base);
    const cv::Point at(static_cast<int>(o.cx) - size.width / 2, static_cast<int>(o.cy) + size.height / 2);
    cv::putText(out, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, {255, 255, 255}, thick + 2, cv::LINE_AA);
    cv::putText(out, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, {0, 0, 0}, thick, cv::LINE_AA);
  }
  write_png(out, path, scan.resolution);  // --dpi when given, else the file's
}

}  // namespace shellfrag::imaging
