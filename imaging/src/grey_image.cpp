#include "shellfrag/imaging/grey_image.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <mutex>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "cv_image.hpp"
#include "shellfrag/core/atomic_file.hpp"
#include "shellfrag/core/errors.hpp"

namespace shellfrag::imaging {
namespace {

// OpenCV logs failed reads to stderr itself; our one-line errors replace those messages.
void silence_opencv_log() {
  static const bool done = [] {
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
    return true;
  }();
  (void)done;
}

// libpng reports a damaged PNG on stderr itself ("libpng error: Read Error") before OpenCV
// returns an empty image; our one-line error replaces it. Points fd 2 at /dev/null while
// alive; a mutex keeps two decodes from interleaving the swap.
class MutedStderr {
 public:
  MutedStderr() : lock_(mutex()) {
    std::fflush(stderr);
    saved_ = ::dup(STDERR_FILENO);
    const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (saved_ >= 0 && null >= 0) ::dup2(null, STDERR_FILENO);
    if (null >= 0) ::close(null);
  }
  ~MutedStderr() {
    std::fflush(stderr);
    if (saved_ >= 0) {
      ::dup2(saved_, STDERR_FILENO);
      ::close(saved_);
    }
  }
  MutedStderr(const MutedStderr&) = delete;
  MutedStderr& operator=(const MutedStderr&) = delete;

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  int saved_ = -1;
};

// CRC-32 of PNG chunks (ISO 3309, polynomial 0xEDB88320), over chunk type and data.
std::uint32_t png_crc(const unsigned char* data, std::size_t n) {
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1U) != 0 ? 0xEDB88320U ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xFFFFFFFFU;
  for (std::size_t i = 0; i < n; ++i) c = table[(c ^ data[i]) & 0xFFU] ^ (c >> 8);
  return c ^ 0xFFFFFFFFU;
}

void put_u32(std::vector<unsigned char>& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<unsigned char>(v >> shift));
}

// Inserts a pHYs chunk (pixels per metre, unit metre) right after IHDR, where PNG wants it.
void insert_png_resolution(std::vector<unsigned char>& png, const Resolution& r) {
  std::vector<unsigned char> chunk;
  put_u32(chunk, 9);
  for (const char c : {'p', 'H', 'Y', 's'}) chunk.push_back(static_cast<unsigned char>(c));
  put_u32(chunk, static_cast<std::uint32_t>(std::lround(r.dpi_x / 0.0254)));
  put_u32(chunk, static_cast<std::uint32_t>(std::lround(r.dpi_y / 0.0254)));
  chunk.push_back(1);
  put_u32(chunk, png_crc(chunk.data() + 4, chunk.size() - 4));
  constexpr std::size_t after_ihdr = 8 + 25;  // signature, then IHDR (length, type, 13 bytes, CRC)
  png.insert(png.begin() + after_ihdr, chunk.begin(), chunk.end());
}

// Inserts a tEXt chunk "Comment\0text" right after IHDR (PNG 1.2 section 11.3.4.3).
void insert_png_comment(std::vector<unsigned char>& png, const std::string& text) {
  std::vector<unsigned char> chunk;
  const std::string keyword = "Comment";
  put_u32(chunk, static_cast<std::uint32_t>(keyword.size() + 1 + text.size()));
  for (const char c : {'t', 'E', 'X', 't'}) chunk.push_back(static_cast<unsigned char>(c));
  chunk.insert(chunk.end(), keyword.begin(), keyword.end());
  chunk.push_back(0);
  chunk.insert(chunk.end(), text.begin(), text.end());
  put_u32(chunk, png_crc(chunk.data() + 4, chunk.size() - 4));
  constexpr std::size_t after_ihdr = 8 + 25;
  png.insert(png.begin() + after_ihdr, chunk.begin(), chunk.end());
}

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

cv::Mat as_mat(const GreyImage& image) {
  return {image.height, image.width, CV_16U, const_cast<std::uint16_t*>(image.values.data())};
}

void write_png(const cv::Mat& image, const std::filesystem::path& path, const std::optional<Resolution>& resolution,
               int compression, const std::string& comment) {
  const std::string name = path.string();
  std::vector<unsigned char> bytes;
  std::vector<int> params;
  if (compression >= 0) params = {cv::IMWRITE_PNG_COMPRESSION, std::min(compression, 9)};
  try {
    if (!cv::imencode(".png", image, bytes, params)) throw InputError(name + ": cannot encode PNG");
  } catch (const cv::Exception& e) {
    throw InputError(name + ": cannot encode PNG (" + e.msg + ")");
  }
  if (!comment.empty()) insert_png_comment(bytes, comment);
  if (resolution) insert_png_resolution(bytes, *resolution);
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  out.flush();
  if (!out) throw InputError(name + ": cannot write image" + errno_reason());
}

bool looks_like_image(const std::filesystem::path& path) {
  silence_opencv_log();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  try {
    return cv::haveImageReader(path.string());
  } catch (const cv::Exception&) {
    return false;
  }
}

GreyImage read_grey_image(const std::filesystem::path& path, FileResolution resolution) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(name + ": no such image file");
  if (!looks_like_image(path)) {
    throw InputError(name + ": not an image in a format this build reads (PNG, TIFF, JPEG, BMP)");
  }
  std::vector<unsigned char> bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (in.bad()) throw InputError(name + ": cannot read image file" + errno_reason());
  }
  cv::Mat raw;
  try {
    const MutedStderr quiet;
    raw = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw InputError(name + ": cannot decode image (" + e.msg + ")");
  }
  if (raw.empty() || raw.rows == 0 || raw.cols == 0) {
    throw InputError(name + ": cannot decode image (truncated, corrupt or zero-size)");
  }
  if (raw.depth() != CV_8U && raw.depth() != CV_16U) {
    throw InputError(name + ": unsupported sample type (only 8- and 16-bit unsigned images)");
  }
  GreyImage image;
  if (resolution == FileResolution::read) image.resolution = parse_resolution(bytes, name);
  bytes = {};
  image.width = raw.cols;
  image.height = raw.rows;
  image.bit_depth = raw.depth() == CV_16U ? 16 : 8;
  image.source_channels = raw.channels();
  cv::Mat grey;
  switch (raw.channels()) {
    case 1:
      grey = raw;
      break;
    case 3:
      cv::cvtColor(raw, grey, cv::COLOR_BGR2GRAY);
      break;
    case 4:
      cv::cvtColor(raw, grey, cv::COLOR_BGRA2GRAY);
      break;
    default:
      throw InputError(name + ": unsupported number of channels " + std::to_string(raw.channels()));
  }
  // Converted straight into the image's own buffer: a header of the right size and type is
  // written in place by convertTo (no second full-size copy).
  image.values.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height));
  cv::Mat values(image.height, image.width, CV_16U, image.values.data());
  grey.convertTo(values, CV_16U);
  if (values.data != reinterpret_cast<unsigned char*>(image.values.data())) {
    throw std::logic_error("read_grey_image: OpenCV reallocated the output buffer");
  }
  return image;
}

std::string read_image_comment(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open image file" + errno_reason());
  static constexpr unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  unsigned char head[8];
  if (!in.read(reinterpret_cast<char*>(head), 8) || !std::equal(signature, signature + 8, head)) return {};
  // Chunks: length (big-endian), type, data, CRC; text chunks come before IDAT.
  while (in.read(reinterpret_cast<char*>(head), 8)) {
    const std::uint32_t length = (std::uint32_t{head[0]} << 24) | (std::uint32_t{head[1]} << 16) |
                                 (std::uint32_t{head[2]} << 8) | std::uint32_t{head[3]};
    const std::string type(reinterpret_cast<const char*>(head + 4), 4);
    if (type == "IDAT" || type == "IEND" || length > (1U << 24)) break;
    std::string data(length, '\0');
    if (!in.read(data.data(), static_cast<std::streamsize>(length))) break;
    in.ignore(4);  // CRC
    if (type == "tEXt" && data.rfind(std::string("Comment\0", 8), 0) == 0) return data.substr(8);
  }
  return {};
}

void write_grey_image(const GreyImage& image, const std::filesystem::path& path, int png_compression,
                      const std::string& comment) {
  const std::string name = path.string();
  const std::size_t expected = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  if (image.width <= 0 || image.height <= 0 || image.values.size() != expected) {
    throw InputError(name + ": image to write has inconsistent size " + std::to_string(image.width) + " x " +
                     std::to_string(image.height) + " with " + std::to_string(image.values.size()) + " values");
  }
  if (image.bit_depth != 8 && image.bit_depth != 16) {
    throw InputError(name + ": bit depth " + std::to_string(image.bit_depth) + " (only 8 or 16)");
  }
  cv::Mat wide(image.height, image.width, CV_16U, const_cast<std::uint16_t*>(image.values.data()));
  cv::Mat out;
  if (image.bit_depth == 8) {
    wide.convertTo(out, CV_8U);
  } else {
    out = wide;
  }
  const std::string ext = lower_extension(path);
  if (ext == ".png") {
    AtomicFile file(path);
    write_png(out, file.temp_path(), image.resolution, png_compression, comment);
    file.commit();
    return;
  }
  std::vector<int> params;
  if (image.resolution && (ext == ".tif" || ext == ".tiff")) {
    params = {cv::IMWRITE_TIFF_RESUNIT, 2,
              cv::IMWRITE_TIFF_XDPI,    static_cast<int>(std::lround(image.resolution->dpi_x)),
              cv::IMWRITE_TIFF_YDPI,    static_cast<int>(std::lround(image.resolution->dpi_y))};
  }
  AtomicFile file(path);  // its temporary name ends in the final name: OpenCV picks the encoder by it
  bool written = false;
  try {
    written = cv::imwrite(file.temp_path().string(), out, params);
  } catch (const cv::Exception& e) {
    throw InputError(name + ": cannot write image (" + e.msg + ")");
  }
  if (!written) throw InputError(name + ": cannot write image (unknown extension or unwritable directory)");
  file.commit();
}

}  // namespace shellfrag::imaging
