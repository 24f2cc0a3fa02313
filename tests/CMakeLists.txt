find_package(GTest REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
include(GoogleTest)

# One test program per module; the CLI tests run the real build/shellfrag.
function(shellfrag_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main shellfrag_warnings
                        shellfrag_executable_defaults)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

shellfrag_test(core_tests
  SOURCES core/atomic_file_test.cpp core/config_test.cpp core/csv_text_test.cpp core/nearest_name_test.cpp core/number_text_test.cpp
          core/json_writer_test.cpp core/sha256_test.cpp core/json_value_test.cpp
          core/utf8_test.cpp core/memory_budget_test.cpp core/file_guards_test.cpp core/printf_text_test.cpp
          core/whole_number_test.cpp core/display_text_test.cpp core/backslash_quoted_test.cpp
          core/enum_names_test.cpp core/json_fields_test.cpp
  LIBS shellfrag_core)
shellfrag_test(compare_tests
  SOURCES io/h5_test.cpp compare/mass_sample_test.cpp compare/mass_sample_io_test.cpp
          compare/interrupted_write_test.cpp
          compare/sample_conversion_test.cpp compare/mass_range_test.cpp
          compare/ls_range_test.cpp
  LIBS shellfrag_compare)
# The statistics of compare/ (GSL behind the library): a separate program so that ctest -R
# compare_stats runs them alone; they read tests/data/clauset-examples/.
shellfrag_test(compare_stats_tests
  SOURCES compare/log_binning_test.cpp compare/power_law_fit_test.cpp compare/power_law_bootstrap_test.cpp
          compare/bounded_cutoff_test.cpp compare/vuong_test.cpp compare/fragment_moments_test.cpp
          compare/two_sample_test.cpp compare/criticality_test.cpp compare/data_collapse_test.cpp
          compare/estimator_table_test.cpp compare/sample_set_fit_test.cpp
  LIBS shellfrag_compare)
target_compile_definitions(compare_stats_tests PRIVATE SHELLFRAG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# The HDF5 tests read the fuzzer's inputs in tests/data/hostile/.
target_compile_definitions(compare_tests PRIVATE SHELLFRAG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# Some tests build foreign HDF5 files (other tools' layouts) with the C API directly.
target_include_directories(compare_tests SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(compare_tests PRIVATE ${HDF5_C_LIBRARIES})
shellfrag_test(sim_tests
  SOURCES sim/sphere_points_test.cpp sim/shell_mesh_test.cpp sim/shell_model_test.cpp sim/simulation_test.cpp
          sim/scene_test.cpp sim/stability_test.cpp sim/run_monitor_test.cpp sim/stop_rule_test.cpp
          sim/damping_law_test.cpp
          sim/work_precision_test.cpp sim/extreme_scene_test.cpp
          sim/numerics_scenes_test.cpp
          sim/simulate_request_test.cpp sim/oscillator_growth_test.cpp
  LIBS shellfrag_sim)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(sim_tests PRIVATE Eigen3::Eigen)  # dense reference solve in stability_test
shellfrag_test(imaging_tests
  SOURCES imaging/grey_image_test.cpp imaging/image_resolution_test.cpp imaging/image_layout_test.cpp imaging/scan_image_test.cpp
          imaging/experiment_test.cpp imaging/square_filter_test.cpp
          imaging/render_scan_test.cpp
          imaging/scan_overrides_test.cpp imaging/scan_to_files_test.cpp
          imaging/render_scan_files_test.cpp
  LIBS shellfrag_imaging)
# The imaging tests draw their synthetic scans with OpenCV (imaging/ is the one module that may).
find_package(OpenCVImaging REQUIRED)
target_link_libraries(imaging_tests PRIVATE OpenCVImaging::OpenCVImaging)
target_include_directories(imaging_tests SYSTEM PRIVATE ${OpenCVImaging_INCLUDE_DIR})
# report/: gnuplot figures, HTML, report sections.
shellfrag_test(report_tests
  SOURCES report/gnuplot_figure_test.cpp report/html_test.cpp report/report_document_test.cpp report/sample_fits_test.cpp report/numerics_section_test.cpp report/criticality_section_test.cpp report/paper_section_test.cpp
          report/report_request_check_test.cpp
  LIBS shellfrag_report)
# match/: the objectives, the interval and the per-shell footing of `shellfrag match`.
shellfrag_test(match_tests
  SOURCES match/match_interval_test.cpp match/match_objective_test.cpp
          match/load_range_test.cpp
  LIBS shellfrag_match)
# End-to-end runs of the real command line, one file per subcommand family.
shellfrag_test(cli_tests
  SOURCES
    cli/cli_test.cpp
    cli/fit_cli_test.cpp
    cli/scan_cli_test.cpp
    cli/simulate_cli_test.cpp
    cli/render_scan_cli_test.cpp
    cli/report_cli_test.cpp
    cli/report_browser_test.cpp
    cli/numerics_cli_test.cpp
    cli/sweep_cli_test.cpp
    cli/hostile_input_test.cpp
    cli/match_cli_test.cpp
  LIBS shellfrag_compare shellfrag_imaging shellfrag_sweep)
target_compile_definitions(cli_tests PRIVATE SHELLFRAG_EXE="$<TARGET_FILE:shellfrag>"
                           SHELLFRAG_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           $<$<BOOL:${SHELLFRAG_WITH_MPI}>:SHELLFRAG_TEST_WITH_MPI>)
# The browser test keeps its screenshot and DOM here (build/test-output/report_browser/).
target_compile_definitions(cli_tests PRIVATE SHELLFRAG_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
add_dependencies(cli_tests shellfrag)
# Load sweeps (sweep/): spec, task list, runner (serial, threads, shards, resume, failures).
shellfrag_test(sweep_tests
  SOURCES sweep/sweep_spec_test.cpp sweep/sweep_runner_test.cpp sweep/criticality_analysis_test.cpp
          sweep/job_count_test.cpp
          sweep/criticality_options_check_test.cpp
          sweep/task_line_test.cpp
          sweep/sweep_summary_text_test.cpp
  LIBS shellfrag_sweep)
target_compile_definitions(sweep_tests PRIVATE SHELLFRAG_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           $<$<BOOL:${SHELLFRAG_WITH_MPI}>:SHELLFRAG_TEST_WITH_MPI>)

# The Python module (python/tests, pytest): each file one ctest, run by Debian's interpreter
# against the module in build/python. No cache or bytecode is written into the source tree.
if(SHELLFRAG_BUILD_PYTHON)
  foreach(part fit scan simulate match example damage_structure beta_window compare_sweeps)
    add_test(NAME Python.${part}
             COMMAND ${SHELLFRAG_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_SOURCE_DIR}/python/tests/test_${part}.py)
    set_tests_properties(Python.${part} PROPERTIES TIMEOUT 600
                         ENVIRONMENT "SHELLFRAG_BUILD_DIR=${CMAKE_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()

# ParaView opens a run's XDMF (Debian's pvpython under its own Xvfb) and renders its crack map to
# build/test-output/paraview/crack-map.png; skipped (exit 77) when pvpython is missing. Not in
# the sanitizer build: ParaView is not ours, and simulate is covered there by the CLI tests.
if(NOT SHELLFRAG_SANITIZE)
  add_test(NAME ParaView.OpensTheRunFileAndRendersTheCrackMap
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/paraview/run_paraview_test.sh $<TARGET_FILE:shellfrag>
                   ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-output/paraview)
  set_tests_properties(ParaView.OpensTheRunFileAndRendersTheCrackMap PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

# Every public header compiles on its own (and twice in one unit: its include guard holds):
# one generated translation unit per header of every module's include/ folder, built with the
# project's warnings. A header that leans on what its includer happened to include fails here.
file(GLOB_RECURSE public_headers CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/*/include/shellfrag/*.hpp)
set(self_contained_sources "")
foreach(header ${public_headers})
  file(RELATIVE_PATH relative ${CMAKE_SOURCE_DIR} ${header})
  string(REGEX REPLACE "^[^/]+/include/" "" include_name ${relative})
  string(MAKE_C_IDENTIFIER ${include_name} stem)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/self_contained/${stem}.cpp)
  set(text "#include \"${include_name}\"\n#include \"${include_name}\"\n")
  if(EXISTS ${source})
    file(READ ${source} old)
  endif()
  if(NOT EXISTS ${source} OR NOT old STREQUAL text)
    file(WRITE ${source} ${text})
  endif()
  list(APPEND self_contained_sources ${source})
endforeach()
add_library(header_self_containment OBJECT ${self_contained_sources})
target_link_libraries(header_self_containment PRIVATE shellfrag_report shellfrag_match shellfrag_sweep
                      shellfrag_imaging shellfrag_sim shellfrag_compare shellfrag_core shellfrag_warnings)
