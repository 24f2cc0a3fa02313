#include "shellfrag/report/numerics_files.hpp"

#include "shellfrag/core/output_files.hpp"
#include "shellfrag/report/gnuplot_figure.hpp"
#include "shellfrag/report/numerics_section.hpp"

namespace shellfrag::report {

std::vector<std::string> write_numerics_files(const std::filesystem::path& dir, const sim::NumericsRecord& record) {
  OutputFiles files(dir);
  files.add("ladder.csv", sim::numerics_ladder_csv(record));
  files.add("orders.csv", sim::numerics_orders_csv(record));
  files.add("stability.csv", sim::numerics_stability_csv(record));
  files.add("numerics.json", sim::numerics_json(record));
  std::vector<std::string> written{"ladder.csv", "orders.csv", "stability.csv", "numerics.json"};
  for (const auto& scene : record.scenes) {
    const auto figure = work_precision_figure(scene.study);
    if (!figure) continue;
    const std::string name = "work_precision-" + scene.study.scene_name + ".svg";
    files.add(name, svg_file_text(*figure));
    written.push_back(name);
  }
  files.commit();
  return written;
}

}  // namespace shellfrag::report
