#pragma once
// What `shellfrag report` is asked for, checked before any input is read, and the earlier
// stages' run times it is given as text.
#include <string>

#include "shellfrag/report/report_assembly.hpp"

namespace shellfrag::report {

// UsageError when no input file is given, the output folder is unusable or --delta is out
// of (0, 5]; InputError for an --overlays folder that does not exist.
void check_report_request(const ReportRequest& request, const std::string& output_dir);

// "scan=1.25" -> {"scan", 1.25, "given on the command line (--stage)"}; UsageError unless
// NAME=SECONDS with a name and SECONDS >= 0.
Stage parse_stage(const std::string& text);

}  // namespace shellfrag::report
