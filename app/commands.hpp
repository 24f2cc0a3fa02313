#pragma once
// The table of subcommands: name -> the function that adds it to the command line.
// Each subcommand lives in its own file, <name>_command.cpp.
#include <CLI/CLI.hpp>
#include <array>
#include <string_view>

namespace shellfrag::app {

void add_info_command(CLI::App& app);
void add_convert_command(CLI::App& app);
void add_scan_command(CLI::App& app);
void add_simulate_command(CLI::App& app);
void add_fit_command(CLI::App& app);
void add_render_scan_command(CLI::App& app);
void add_report_command(CLI::App& app);
void add_numerics_command(CLI::App& app);
void add_sweep_command(CLI::App& app);
void add_criticality_command(CLI::App& app);
void add_match_command(CLI::App& app);

struct Command {
  std::string_view name;
  void (*add)(CLI::App&);
};

inline constexpr std::array commands{
    Command{"info", add_info_command},         Command{"convert", add_convert_command},
    Command{"scan", add_scan_command},         Command{"render-scan", add_render_scan_command},
    Command{"simulate", add_simulate_command}, Command{"numerics", add_numerics_command},
    Command{"sweep", add_sweep_command},       Command{"criticality", add_criticality_command},
    Command{"match", add_match_command},       Command{"fit", add_fit_command},
    Command{"report", add_report_command},
};

}  // namespace shellfrag::app
