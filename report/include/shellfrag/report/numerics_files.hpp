#pragma once
// The files of `shellfrag numerics` in one folder: ladder.csv, orders.csv, stability.csv,
// numerics.json (sim/numerics_record.hpp) and one work-precision figure per scene with a
// ladder (work_precision-NAME.svg, the report's figure), renamed into place together at the
// end: a study that fails leaves nothing behind (the folder is made only then).
#include <filesystem>
#include <string>
#include <vector>

#include "shellfrag/sim/numerics_record.hpp"

namespace shellfrag::report {

// The names of the files written, in order.
std::vector<std::string> write_numerics_files(const std::filesystem::path& dir, const sim::NumericsRecord& record);

}  // namespace shellfrag::report
