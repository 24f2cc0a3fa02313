#include "shellfrag/imaging/scan_overrides.hpp"

#include <gtest/gtest.h>

#include <string>

#include "shellfrag/core/errors.hpp"
#include "shellfrag/imaging/scan_settings.hpp"
#include "support/error_message.hpp"

namespace shellfrag::imaging {
namespace {

ScanSettings settings_of(const ScanOverrides& o) {
  Config config = scan_config(o);
  return read_scan_settings(config);
}

std::string usage_error_of(const ScanOverrides& o) {
  return testing::error_message_of<UsageError>([&] { scan_config(o); });
}

TEST(ScanOverrides, NothingGivenIsTheDefaults) {
  const ScanSettings s = settings_of({});
  const ScanSettings d;
  EXPECT_FALSE(s.dpi);
  EXPECT_EQ(s.threshold, d.threshold);
  EXPECT_EQ(s.illumination, Illumination::none);
  EXPECT_EQ(s.connectivity, d.connectivity);
  EXPECT_TRUE(s.fill_holes);
}

TEST(ScanOverrides, OptionsBecomeTheirKeys) {
  // Built in one initializer: assigning a string to an empty optional member trips GCC 12's
  // -Wmaybe-uninitialized under the sanitizers (a false positive).
  const ScanOverrides o{.dpi = 600,
                        .foreground = "bright",
                        .threshold = "100.5",
                        .connectivity = 4,
                        .split_fraction = 0.4,
                        .dust = 7,
                        .no_fill_holes = true,
                        .split = true,
                        .loading = "impact",
                        .drop_height = 0.3,
                        .eggs = 20};
  const ScanSettings s = settings_of(o);
  EXPECT_EQ(s.dpi, 600.0);
  EXPECT_EQ(s.foreground, Foreground::bright);
  EXPECT_EQ(s.threshold, ThresholdMethod::fixed);
  EXPECT_EQ(s.threshold_value, 100.5);
  EXPECT_EQ(s.connectivity, 4);
  EXPECT_FALSE(s.fill_holes);
  EXPECT_EQ(s.dust_px, 7);
  EXPECT_TRUE(s.split);
  EXPECT_EQ(s.split_peak_fraction, 0.4);
  EXPECT_EQ(s.experiment.loading, Loading::impact);
  EXPECT_EQ(s.experiment.drop_height_m, 0.3);
  EXPECT_EQ(s.experiment.eggs, 20);
}

TEST(ScanOverrides, SetAssignmentsComeLast) {
  const ScanOverrides o{.set = {"threshold.offset=8"}, .threshold = "adaptive", .adaptive_offset = 5};
  const ScanSettings s = settings_of(o);
  EXPECT_EQ(s.threshold, ThresholdMethod::adaptive);
  EXPECT_EQ(s.adaptive_offset, 8.0);
}

TEST(ScanOverrides, RefusesWhatNoKeyCouldHold) {
  EXPECT_EQ(usage_error_of(ScanOverrides{.threshold = "12x"}),
            "--threshold '12x': expected otsu, adaptive or a grey value");
  EXPECT_EQ(usage_error_of(ScanOverrides{.threshold = "inf"}),
            "--threshold 'inf': expected otsu, adaptive or a grey value");
  EXPECT_EQ(usage_error_of(ScanOverrides{.flat = "blank.png", .background = true}),
            "--flat and --background-correction exclude each other (one illumination correction)");
  EXPECT_NE(usage_error_of(ScanOverrides{.dpi = 0}).find("--dpi 0: out of range, allowed "), std::string::npos);
}

TEST(ScanOverrides, AMissingConfigFileIsAnInputError) {
  ScanOverrides o;
  o.config_file = "/nonexistent/scan.toml";
  EXPECT_THROW(scan_config(o), InputError);
}

}  // namespace
}  // namespace shellfrag::imaging
