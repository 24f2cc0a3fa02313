// GCC 12 with the sanitizers reports -Wmaybe-uninitialized inside std::string when a test assigns
// a string to an empty std::optional<std::string> member (a false positive: the optional is
// disengaged, nothing is read). The warning points into <string>, so it is turned off before
// any header.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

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
  ScanOverrides o;
  o.dpi = 600;
  o.foreground = "bright";
  o.threshold = "100.5";
  o.connectivity = 4;
  o.no_fill_holes = true;
  o.dust = 7;
  o.split = true;
  o.split_fraction = 0.4;
  o.loading = "impact";
  o.drop_height = 0.3;
  o.eggs = 20;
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
  ScanOverrides o;
  o.threshold = "adaptive";
  o.adaptive_offset = 5;
  o.set = {"threshold.offset=8"};
  const ScanSettings s = settings_of(o);
  EXPECT_EQ(s.threshold, ThresholdMethod::adaptive);
  EXPECT_EQ(s.adaptive_offset, 8.0);
}

TEST(ScanOverrides, RefusesWhatNoKeyCouldHold) {
  ScanOverrides bad_threshold;
  bad_threshold.threshold = "12x";
  EXPECT_EQ(usage_error_of(bad_threshold), "--threshold '12x': expected otsu, adaptive or a grey value");
  bad_threshold.threshold = "inf";
  EXPECT_EQ(usage_error_of(bad_threshold), "--threshold 'inf': expected otsu, adaptive or a grey value");

  ScanOverrides both;
  both.flat = "blank.png";
  both.background = true;
  EXPECT_EQ(usage_error_of(both),
            "--flat and --background-correction exclude each other (one illumination correction)");

  ScanOverrides dpi;
  dpi.dpi = 0;
  EXPECT_NE(usage_error_of(dpi).find("--dpi 0: out of range, allowed "), std::string::npos);
}

TEST(ScanOverrides, AMissingConfigFileIsAnInputError) {
  ScanOverrides o;
  o.config_file = "/nonexistent/scan.toml";
  EXPECT_THROW(scan_config(o), InputError);
}

}  // namespace
}  // namespace shellfrag::imaging
