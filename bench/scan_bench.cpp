// Speed of `shellfrag scan` on a 600-dpi A4 page: about 4960 x 7016 px holding about 2000
// fragments, labelled on one core (target: <= 2 s). Prints the time per stage, the total,
// the peak resident memory (getrusage ru_maxrss) and whether every drawn fragment was found.
//
//   build/bench/bench_scan [--threads N] [--repeat R] [--split 1] [--background R] [--write PAGE.png]
//
// --split 1 adds the watershed split, --background R the illumination correction with a
// background estimated over a (2R+1)^2 window (both off by default, as in `scan`); --write
// saves the page (with its 600 dpi) to try `shellfrag scan` on it.
//
// The page is drawn here (seeded): star-shaped fragments of random size and shape, one per
// cell of a 40 x 50 grid so that none touch, every fifth with a hole, plus dust specks.
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <random>
#include <string>

#include "shellfrag/imaging/grey_image.hpp"
#include "shellfrag/imaging/scan_image.hpp"

using namespace shellfrag::imaging;

namespace {

struct Page {
  GreyImage image;
  int fragments = 0;
  int specks = 0;
};

Page draw_page() {
  constexpr int width = 4960, height = 7016, columns = 40, rows = 50;  // A4 at 600 dpi
  Page page;
  page.image = GreyImage{width, height, 8, 1, std::vector<std::uint16_t>(std::size_t{width} * height, 235), {}};
  page.image.resolution = Resolution{600, 600, "bench"};
  std::mt19937_64 rng(20050116);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int cw = width / columns, ch = height / rows;
  for (int row = 0; row < rows; ++row) {
    for (int col = 0; col < columns; ++col) {
      // Radius from a broad distribution (power-law-ish masses), shape from three harmonics.
      const double radius = 4.0 + 50.0 * std::pow(u(rng), 2.5);
      const double a1 = 0.25 * u(rng), a2 = 0.15 * u(rng), a3 = 0.1 * u(rng);
      const double p1 = 6.3 * u(rng), p2 = 6.3 * u(rng), p3 = 6.3 * u(rng);
      const bool hole = (row * columns + col) % 5 == 0 && radius > 20;
      const double cx = col * cw + cw / 2.0, cy = row * ch + ch / 2.0;
      const int r = static_cast<int>(radius * 1.5) + 1;
      for (int y = static_cast<int>(cy) - r; y <= static_cast<int>(cy) + r; ++y) {
        for (int x = static_cast<int>(cx) - r; x <= static_cast<int>(cx) + r; ++x) {
          const double dx = x - cx, dy = y - cy, d = std::hypot(dx, dy), t = std::atan2(dy, dx);
          const double edge =
              radius * (1 + a1 * std::sin(2 * t + p1) + a2 * std::sin(3 * t + p2) + a3 * std::sin(5 * t + p3));
          if (d < edge && !(hole && d < radius * 0.3)) page.image.values[std::size_t(y) * width + x] = 60;
        }
      }
      ++page.fragments;
      // A dust speck of 1-3 px in the cell's corner.
      const int sx = col * cw + 3, sy = row * ch + 3, n = 1 + static_cast<int>(u(rng) * 3);
      for (int k = 0; k < n; ++k) page.image.values[std::size_t(sy) * width + sx + k] = 60;
      ++page.specks;
    }
  }
  return page;
}

double peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // kilobytes on Linux
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 1, repeat = 3, split = 0, background = 0;
  std::string write;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--threads") == 0) threads = std::stoi(argv[i + 1]);
    if (std::strcmp(argv[i], "--repeat") == 0) repeat = std::stoi(argv[i + 1]);
    if (std::strcmp(argv[i], "--split") == 0) split = std::stoi(argv[i + 1]);
    if (std::strcmp(argv[i], "--background") == 0) background = std::stoi(argv[i + 1]);
    if (std::strcmp(argv[i], "--write") == 0) write = argv[i + 1];
  }
  set_image_threads(threads);
  const Page page = draw_page();
  std::printf("page: %d x %d px (A4 at 600 dpi), %d fragments drawn, %d dust specks; OpenCV threads: %d\n",
              page.image.width, page.image.height, page.fragments, page.specks, threads);
  std::printf("memory after drawing: peak RSS %.0f MiB\n", peak_rss_mib());
  if (!write.empty()) {
    write_grey_image(page.image, write);
    std::printf("wrote %s\n", write.c_str());
  }
  ScanSettings settings;
  settings.dust_px = 10;
  settings.split = split != 0;
  if (background > 0) {
    settings.illumination = Illumination::background;
    settings.background_radius = background;
  }
  double best = 1e300;
  for (int r = 0; r < repeat; ++r) {
    const auto start = std::chrono::steady_clock::now();
    const ImageScan scan = scan_image(page.image, settings);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("run %d: %.3f s total (", r + 1, seconds);
    for (std::size_t k = 0; k < scan.stage_seconds.size(); ++k) {
      std::printf("%s%s %.3f", k ? ", " : "", scan.stage_seconds[k].first.c_str(), scan.stage_seconds[k].second);
    }
    std::printf("); %lld fragments, %lld dust, %lld hole px, %lld split%s\n",
                static_cast<long long>(scan.count(ObjectKind::fragment)),
                static_cast<long long>(scan.count(ObjectKind::dust)), static_cast<long long>(scan.hole_px),
                static_cast<long long>(scan.objects_split),
                scan.count(ObjectKind::fragment) == page.fragments && scan.count(ObjectKind::dust) == page.specks
                    ? ", all found"
                    : ", MISMATCH with the drawing");
    best = std::min(best, seconds);
  }
  std::printf("best of %d: %.3f s (target <= 2 s on one core); peak RSS %.0f MiB\n", repeat, best, peak_rss_mib());
  return 0;
}
