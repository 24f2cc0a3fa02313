find_package(CLI11 2 REQUIRED CONFIG)

add_executable(shellfrag
  main.cpp
  command_line.cpp
  convert_command.cpp
  fit_command.cpp
  info_command.cpp
  numerics_command.cpp
  scan_command.cpp
  simulate_command.cpp
  render_scan_command.cpp
  report_command.cpp
  sweep_command.cpp
  criticality_command.cpp
  match_command.cpp)
target_link_libraries(shellfrag PRIVATE shellfrag_report shellfrag_match shellfrag_sweep shellfrag_compare shellfrag_io shellfrag_sim shellfrag_imaging shellfrag_core
                      CLI11::CLI11 shellfrag_warnings shellfrag_executable_defaults)
# build/shellfrag is the command (README): put it at the top of the build tree.
set_target_properties(shellfrag PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
