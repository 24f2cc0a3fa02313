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
#include "image_layout.hpp"
#include "shellfrag/core/atomic_file.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/memory_budget.hpp"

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

// The decoders report damage on stderr themselves: libpng ("libpng error: Read Error") before
// OpenCV returns an empty image, libjpeg ("Premature end of JPEG file", "Corrupt JPEG data")
// while OpenCV returns an image padded with grey, which would scan to wrong masses. Points fd 2
// at a temporary file while alive; text() is what the decoder wrote, which the caller turns
// into a one-line error. A mutex keeps two decodes from interleaving the swap.
class CapturedStderr {
 public:
  CapturedStderr() : lock_(mutex()), capture_(std::tmpfile()) {
    std::fflush(stderr);
    saved_ = ::dup(STDERR_FILENO);
    if (saved_ >= 0 && capture_ != nullptr) ::dup2(::fileno(capture_), STDERR_FILENO);
  }
  ~CapturedStderr() {
    restore();
    if (capture_ != nullptr) std::fclose(capture_);
  }
  CapturedStderr(const CapturedStderr&) = delete;
  CapturedStderr& operator=(const CapturedStderr&) = delete;

  // Restores stderr and returns what was written meanwhile.
  std::string text() {
    restore();
    std::string out;
    if (capture_ == nullptr) return out;
    std::rewind(capture_);
    char buffer[4096];
    for (std::size_t n = 0; (n = std::fread(buffer, 1, sizeof buffer, capture_)) > 0 && out.size() < 65536;) {
      out.append(buffer, n);
    }
    return out;
  }

 private:
  void restore() {
    std::fflush(stderr);
    if (saved_ >= 0) {
      ::dup2(saved_, STDERR_FILENO);
      ::close(saved_);
      saved_ = -1;
    }
  }
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  std::FILE* capture_ = nullptr;
  int saved_ = -1;
};

// The first line of a libjpeg complaint in `text` ("" when none): a JPEG that decodes only
// with it is truncated or corrupt.
std::string jpeg_damage(const std::string& text) {
  for (const char* sign : {"Premature end of JPEG file", "Corrupt JPEG data", "JPEG datastream contains no image"}) {
    const auto at = text.find(sign);
    if (at != std::string::npos) return text.substr(at, text.find('\n', at) - at);
  }
  return "";
}

// Whether a JPEG's bytes run to its end-of-image marker. OpenCV decodes from memory with a
// source that pads a truncated file with grey without a word (libjpeg's own file source
// warns), and the padding scans as a wrong piece. Walks the marker segments by their lengths
// (an EXIF thumbnail's markers stay inside its APP1 segment), and the entropy-coded data of
// each scan up to the next marker (FF followed by anything but 00 or a restart marker).
bool jpeg_reaches_its_end(const std::vector<unsigned char>& b) {
  const std::size_t n = b.size();
  std::size_t pos = 2;  // after SOI
  while (pos + 1 < n) {
    if (b[pos] != 0xFF) return false;                 // not at a marker: damaged
    while (pos + 1 < n && b[pos + 1] == 0xFF) ++pos;  // fill bytes
    if (pos + 1 >= n) return false;
    const unsigned char marker = b[pos + 1];
    if (marker == 0xD9) return true;  // EOI
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) {
      pos += 2;
      continue;
    }
    if (pos + 3 >= n) return false;
    const std::size_t length = (static_cast<std::size_t>(b[pos + 2]) << 8) | b[pos + 3];
    if (length < 2 || pos + 2 + length > n) return false;
    pos += 2 + length;
    if (marker == 0xDA) {  // SOS: entropy-coded data up to the next marker
      while (pos + 1 < n && !(b[pos] == 0xFF && b[pos + 1] != 0x00 && !(b[pos + 1] >= 0xD0 && b[pos + 1] <= 0xD7))) {
        ++pos;
      }
    }
  }
  return false;
}

// OpenCV's own decoder limits (CV_IO_MAX_IMAGE_PIXELS, CV_IO_MAX_IMAGE_WIDTH/HEIGHT defaults),
// checked first so that a larger image is refused with our message, not an assertion text.
constexpr std::uint64_t max_decoded_pixels = std::uint64_t{1} << 30;
constexpr std::uint64_t max_decoded_side = std::uint64_t{1} << 20;

// The first line of an OpenCV message, without its trailing newline.
std::string first_line(const std::string& text) {
  const auto end = text.find_first_of("\r\n");
  return text.substr(0, end);
}

// Pages of a multi-image file (TIFF); 1 for the others or when OpenCV cannot tell.
std::size_t image_count(const std::filesystem::path& path) {
  try {
    const CapturedStderr quiet;
    return cv::imcount(path.string());
  } catch (const cv::Exception&) {
    return 1;
  }
}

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
  // The metadata first: an absurd resolution is refused before a decode of minutes.
  GreyImage image;
  if (resolution == FileResolution::read) image.resolution = parse_resolution(bytes, name);
  // The size is read from the header before anything is decoded: a small file can claim a
  // huge image (a decompression bomb), which is refused here with its numbers.
  std::string size_text = "the image";
  if (const auto layout = read_image_layout(bytes)) {
    size_text = std::to_string(layout->width) + " x " + std::to_string(layout->height) + " px";
    if (layout->width > max_decoded_side || layout->height > max_decoded_side ||
        layout->width * layout->height > max_decoded_pixels) {
      throw InputError(name + ": " + size_text +
                       " is larger than the decoder reads (at most 2^30 pixels, 2^20 per side)");
    }
    require_memory(decode_bytes(*layout), name + ": " + size_text);
  }
  cv::Mat raw;
  std::string complaints;
  try {
    CapturedStderr decoder;
    raw = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
    complaints = decoder.text();
  } catch (const cv::Exception& e) {
    throw InputError(name + ": cannot decode image (" + first_line(e.msg) + ")");
  } catch (const std::bad_alloc&) {
    throw InputError(name + ": out of memory while decoding " + size_text);
  }
  if (bytes.size() >= 2 && bytes[0] == 0xFF && bytes[1] == 0xD8 && !jpeg_reaches_its_end(bytes)) {
    throw InputError(name + ": truncated JPEG (its data end before the end-of-image marker)");
  }
  if (const std::string damage = jpeg_damage(complaints); !damage.empty()) {
    throw InputError(name + ": truncated or corrupt JPEG (libjpeg: " + damage + ")");
  }
  // One image per file: the later pages of a multi-page TIFF would be silently left out.
  if (const std::size_t pages = image_count(path); pages > 1) {
    throw InputError(name + ": " + std::to_string(pages) + " pages; scan reads one image per file (split the pages)");
  }
  if (raw.empty() || raw.rows == 0 || raw.cols == 0) {
    throw InputError(name + ": cannot decode image (truncated, corrupt or zero-size)");
  }
  if (raw.depth() != CV_8U && raw.depth() != CV_16U) {
    throw InputError(name + ": unsupported sample type (only 8- and 16-bit unsigned images)");
  }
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
