#pragma once
// The text `shellfrag numerics` prints for one scene's study: the mesh, the convergence orders,
// the work-precision ladder and the stability table. The numbers are numerics.json's
// (numerics_record.hpp); this is their reading for a person.
#include <ostream>

#include "shellfrag/sim/work_precision.hpp"

namespace shellfrag::sim {

void write_numerics_text(std::ostream& out, const WorkPrecisionStudy& study, const WorkPrecisionOptions& options);

}  // namespace shellfrag::sim
