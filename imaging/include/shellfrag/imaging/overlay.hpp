#pragma once
// The quality-control picture of one scanned image: the scan in grey, every fragment of the
// sample tinted in its own colour and numbered with its label at its centroid, dust in red
// and ringed in red (a speck of one pixel is otherwise invisible on a page), fragments
// excluded for touching the border in blue (both unnumbered), so that a person sees at a
// glance whether the segmentation is right.
#include <filesystem>

#include "shellfrag/imaging/grey_image.hpp"
#include "shellfrag/imaging/scan_image.hpp"

namespace shellfrag::imaging {

// Colour (8-bit RGB) of fragment `label` in the overlay: a fixed function of the label,
// hues between yellow and cyan only, never close to grey, red or blue.
struct Rgb {
  unsigned char r, g, b;
};
Rgb fragment_colour(std::int64_t label);

// Colours of the other kinds.
inline constexpr Rgb dust_colour{230, 0, 0};
inline constexpr Rgb border_colour{0, 70, 255};

// Writes the overlay of `scan` (whose labels must be present) over `image` as PNG to `path`
// directly (callers wanting atomic output pass an AtomicFile's temp_path()). The overlay
// carries the scan's resolution (--dpi or the file's). InputError naming the file on failure.
void write_overlay(const GreyImage& image, const ImageScan& scan, const std::filesystem::path& path);

}  // namespace shellfrag::imaging
