#include <filesystem>
#include <sstream>

#include "report_text.hpp"
#include "shellfrag/imaging/thumbnail.hpp"
#include "shellfrag/report/base64.hpp"
#include "shellfrag/report/experiment_model_sections.hpp"
#include "shellfrag/report/html.hpp"

namespace shellfrag::report {

std::optional<ReportSection> scan_overlays_section(const std::vector<ExperimentInput>& experiments,
                                                   const std::vector<std::string>& overlay_dirs) {
  struct Shown {
    std::string experiment, image, overlay;
    std::int64_t fragments = 0, dust = 0;
    int width = 0, height = 0;
  };
  std::vector<Shown> shown;
  std::ostringstream h;
  for (const ExperimentInput& e : experiments) {
    std::ostringstream thumbs;
    for (const ScannedImageInfo& image : e.images) {
      for (const auto& dir : overlay_dirs) {
        const std::filesystem::path overlay = std::filesystem::path(dir) / (image.name + ".overlay.png");
        std::error_code ec;
        if (!std::filesystem::is_regular_file(overlay, ec)) continue;
        const imaging::Thumbnail t = imaging::png_thumbnail(overlay, 640);
        thumbs << "<figure><img src=\"data:image/png;base64," << base64(t.png) << "\" width=\"" << t.width
               << "\" height=\"" << t.height << "\" alt=\"QC overlay of " << html_escape(image.name)
               << "\"><figcaption>" << html_escape(image.name) << ": " << image.fragments << " fragments, "
               << image.dust_count << " dust" << (image.dpi > 0 ? ", " + num(image.dpi, 4) + " dpi" : "") << " ("
               << t.source_width << " &times; " << t.source_height << " px)</figcaption></figure>\n";
        shown.push_back({e.label, image.name, overlay.string(), image.fragments, image.dust_count, t.source_width,
                         t.source_height});
        break;
      }
    }
    if (!thumbs.str().empty()) {
      h << "<h3>" << html_escape(e.label) << (e.synthetic ? " <span class=\"note\">(synthetic scans)</span>" : "")
        << "</h3>\n<div class=\"thumbs\">\n"
        << thumbs.str() << "</div>\n";
    }
  }
  if (shown.empty()) return std::nullopt;
  h << "<p class=\"note\">QC overlays written by <code>shellfrag scan --overlay</code>, shrunk by area averaging: "
       "fragments tinted yellow to cyan and numbered, dust red and ringed, excluded border objects blue.</p>\n";
  ReportSection section{"scans", "Scans: QC overlays", h.str(), nullptr};
  section.write_numbers = [shown](JsonWriter& w) {
    w.objects(shown, [&](const Shown& s) {
      w.key("experiment").value(s.experiment);
      w.key("image").value(s.image);
      w.key("overlay").value(s.overlay);
      w.key("fragments").value(s.fragments);
      w.key("dust").value(s.dust);
      w.key("width").value(s.width);
      w.key("height").value(s.height);
    });
  };
  return section;
}

}  // namespace shellfrag::report
