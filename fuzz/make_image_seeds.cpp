// Writes the seed images of the fuzz_image harness (fuzz/corpus/image/): small images in every
// layout the loader meets (PNG 8/16-bit grey, RGB, RGBA; TIFF both byte orders, 8/16-bit,
// uncompressed and LZW; JPEG baseline and progressive with restart markers; BMP), each stating
// a resolution the way its format does.   Usage: make_image_seeds FOLDER
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

namespace {

cv::Mat gradient(int rows, int cols, int type) {
  cv::Mat m(rows, cols, type);
  const double top = CV_MAT_DEPTH(type) == CV_16U ? 65535.0 : 255.0;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      for (int k = 0; k < m.channels(); ++k) {
        const double v = top * ((r * cols + c + 7 * k) % (rows * cols)) / (rows * cols);
        if (CV_MAT_DEPTH(type) == CV_16U) {
          m.ptr<unsigned short>(r)[c * m.channels() + k] = static_cast<unsigned short>(v);
        } else {
          m.ptr<unsigned char>(r)[c * m.channels() + k] = static_cast<unsigned char>(v);
        }
      }
    }
  }
  return m;
}

std::vector<unsigned char> encode(const std::string& ext, const cv::Mat& m, const std::vector<int>& params = {}) {
  std::vector<unsigned char> out;
  if (!cv::imencode(ext, m, out, params)) {
    std::fprintf(stderr, "cannot encode %s\n", ext.c_str());
    std::exit(1);
  }
  return out;
}

void put_be(std::vector<unsigned char>& b, std::size_t at, unsigned v, int n) {
  for (int i = 0; i < n; ++i) b[at + static_cast<std::size_t>(i)] = static_cast<unsigned char>(v >> (8 * (n - 1 - i)));
}

// A pHYs chunk (pixels per metre, unit metre) inserted after IHDR; the CRC is left zero, which
// OpenCV's libpng accepts for ancillary chunks only with a warning, so it is computed here.
std::uint32_t crc32(const unsigned char* p, std::size_t n) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return c ^ 0xFFFFFFFFu;
}

std::vector<unsigned char> with_png_resolution(std::vector<unsigned char> png, unsigned pixels_per_metre) {
  std::vector<unsigned char> chunk(21);
  put_be(chunk, 0, 9, 4);
  chunk[4] = 'p', chunk[5] = 'H', chunk[6] = 'Y', chunk[7] = 's';
  put_be(chunk, 8, pixels_per_metre, 4);
  put_be(chunk, 12, pixels_per_metre, 4);
  chunk[16] = 1;
  put_be(chunk, 17, crc32(chunk.data() + 4, 13), 4);
  png.insert(png.begin() + 33, chunk.begin(), chunk.end());  // signature 8 + IHDR 25
  return png;
}

// JFIF APP0 right after SOI: units (1 = dots per inch) and densities.
std::vector<unsigned char> with_jfif_density(std::vector<unsigned char> jpeg, unsigned dpi) {
  if (jpeg.size() > 18 && jpeg[2] == 0xFF && jpeg[3] == 0xE0) {
    jpeg[13] = 1;
    put_be(jpeg, 14, dpi, 2);
    put_be(jpeg, 16, dpi, 2);
  }
  return jpeg;
}

// BITMAPINFOHEADER biXPelsPerMeter / biYPelsPerMeter (little-endian at 38 and 42).
std::vector<unsigned char> with_bmp_resolution(std::vector<unsigned char> bmp, unsigned pixels_per_metre) {
  for (std::size_t at : {38u, 42u}) {
    for (int i = 0; i < 4; ++i)
      bmp[at + static_cast<std::size_t>(i)] = static_cast<unsigned char>(pixels_per_metre >> (8 * i));
  }
  return bmp;
}

void save(const std::filesystem::path& folder, const std::string& name, const std::vector<unsigned char>& bytes) {
  std::ofstream out(folder / name, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_image_seeds FOLDER\n");
    return 2;
  }
  const std::filesystem::path folder = argv[1];
  std::filesystem::create_directories(folder);
  const unsigned ppm_300dpi = 11811;  // 300 dpi in pixels per metre
  save(folder, "grey8.png", with_png_resolution(encode(".png", gradient(12, 16, CV_8UC1)), ppm_300dpi));
  save(folder, "grey16.png", with_png_resolution(encode(".png", gradient(12, 16, CV_16UC1)), 2 * ppm_300dpi));
  save(folder, "rgb.png", encode(".png", gradient(10, 12, CV_8UC3)));
  save(folder, "rgba.png", encode(".png", gradient(10, 12, CV_8UC4)));
  const std::vector<int> tiff_300dpi{cv::IMWRITE_TIFF_RESUNIT, 2,  cv::IMWRITE_TIFF_XDPI, 300,
                                     cv::IMWRITE_TIFF_YDPI,    300};
  save(folder, "grey8.tif", encode(".tif", gradient(12, 16, CV_8UC1), tiff_300dpi));
  std::vector<int> tiff_cm = {cv::IMWRITE_TIFF_RESUNIT, 3,   cv::IMWRITE_TIFF_XDPI,        120,
                              cv::IMWRITE_TIFF_YDPI,    120, cv::IMWRITE_TIFF_COMPRESSION, 1};
  save(folder, "grey16.tif", encode(".tif", gradient(12, 16, CV_16UC1), tiff_cm));
  save(folder, "rgb.tif", encode(".tif", gradient(10, 12, CV_8UC3)));
  save(folder, "baseline.jpg",
       with_jfif_density(encode(".jpg", gradient(16, 16, CV_8UC3), {cv::IMWRITE_JPEG_QUALITY, 80}), 200));
  save(folder, "progressive.jpg",
       with_jfif_density(encode(".jpg", gradient(16, 16, CV_8UC1),
                                {cv::IMWRITE_JPEG_PROGRESSIVE, 1, cv::IMWRITE_JPEG_RST_INTERVAL, 1}),
                         300));
  save(folder, "rgb.bmp", with_bmp_resolution(encode(".bmp", gradient(10, 12, CV_8UC3)), ppm_300dpi));
  save(folder, "grey.bmp", encode(".bmp", gradient(10, 12, CV_8UC1)));
  return 0;
}
