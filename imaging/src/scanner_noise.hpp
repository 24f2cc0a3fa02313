#pragma once
// Inside imaging/ only: the scanner effects of render_scan.hpp on a float grey image.
#include <cstdint>
#include <opencv2/core.hpp>
#include <random>

namespace shellfrag::imaging {

// Gaussian blur with sigma `sigma_px` (no-op for 0).
void blur_image(cv::Mat& grey, double sigma_px);

// Multiplies by 1 - drop * s(x, y), s rising linearly from 0 to 1 across the page along a
// direction drawn from `rng`.
void uneven_illumination(cv::Mat& grey, double drop, std::mt19937_64& rng);

// Adds N(0, sigma^2) to every pixel (Box-Muller on the 64-bit Mersenne twister, the same
// numbers on every platform).
void gaussian_noise(cv::Mat& grey, double sigma, std::mt19937_64& rng);

// A uniform double in [0, 1) from 53 random bits.
double unit_uniform(std::mt19937_64& rng);

}  // namespace shellfrag::imaging
