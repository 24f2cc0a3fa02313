#pragma once
// Inside imaging/ only: the OpenCV-level stages of scan_image (see scan_image.hpp).
#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "shellfrag/imaging/scan_image.hpp"
#include "shellfrag/imaging/scan_settings.hpp"

namespace shellfrag::imaging {

// Illumination correction (illumination.cpp). `grey` CV_16U with values in [0, max_value].
// Models multiplicative shading, I = R * S(x, y): returns round(I * mean(S) / max(S, 1))
// clipped to [0, max_value], CV_16U. S is the flat (`flat`, CV_16U, same size) or, for
// Illumination::background, the image's closing by a (2r+1)^2 square (square_filter.hpp;
// removes every dark object narrower than 2r+1) for dark foreground, its opening for bright.
cv::Mat correct_illumination(const cv::Mat& grey, Illumination method, Foreground foreground, int radius,
                             const cv::Mat* flat, int max_value);

// Threshold -> foreground mask (foreground_mask.cpp): CV_8U, 255 foreground, 0 background.
// `threshold_used` gets the value applied (nullopt for adaptive).
cv::Mat foreground_mask(const cv::Mat& grey, const ScanSettings& settings, int max_value,
                        std::optional<double>& threshold_used);

// Connected components of `mask` (labelling.cpp) under `connectivity` (4 or 8): CV_32S
// labels 0 background, 1..count. With fill_holes, every background pixel enclosed by an
// object (in a part of the object's complement, taken with the other connectivity, 8 <-> 4,
// that does not reach the image's outside) takes the label of the innermost such object;
// objects lying inside a hole stay objects of their own. Returns the number of hole pixels
// filled.
std::int64_t label_objects(const cv::Mat& mask, int connectivity, bool fill_holes, cv::Mat& labels, int& count);

// Per-object measurement (object_measure.cpp), objects in label order; renumbers `labels`
// so that labels follow the raster order of each object's first pixel.
std::vector<ImageObject> measure_objects(cv::Mat& labels, int count);

// Split of touching objects (split_touching.cpp): within each object, markers are the
// connected parts where the Euclidean distance to the background reaches peak_fraction of
// the object's largest distance; with two or more markers the watershed of the negated
// distance divides the object, and the watershed lines are given to a neighbouring part so
// that no pixel is lost. New parts get labels count+1, ...; returns the number of objects
// split. `objects` are the measured objects (for their boxes).
std::int64_t split_touching(cv::Mat& labels, int& count, const std::vector<ImageObject>& objects, double peak_fraction);

}  // namespace shellfrag::imaging
