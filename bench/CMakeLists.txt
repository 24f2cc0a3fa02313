find_package(benchmark REQUIRED)

# Benchmarks print figures; they are not tests and never run under ctest.
add_executable(bench_mass_sample_io mass_sample_io_bench.cpp)
target_link_libraries(bench_mass_sample_io PRIVATE shellfrag_compare benchmark::benchmark shellfrag_warnings)

# Labelling a 600-dpi A4 scan with ~2000 fragments (plain main; prints stage times and memory).
add_executable(bench_scan scan_bench.cpp)
target_link_libraries(bench_scan PRIVATE shellfrag_imaging shellfrag_warnings)

# The shell DEM step: ns per spring update, node-steps/s (plain main).
add_executable(bench_sim_step sim_step_bench.cpp)
target_link_libraries(bench_sim_step PRIVATE shellfrag_sim shellfrag_warnings)

# Speed targets of the statistics (xmin scan, bootstrap); plain main printing figures.
add_executable(bench_power_law_fit power_law_fit_bench.cpp)
target_link_libraries(bench_power_law_fit PRIVATE shellfrag_compare shellfrag_warnings)

# Memory per node for N = 100 .. 10^6 (peak RSS, one process per N) and the energy drift of
# an undamped shell over 10^6 steps (plain main; issue 7).
add_executable(bench_sim_scaling sim_scaling_bench.cpp)
target_link_libraries(bench_sim_scaling PRIVATE shellfrag_sim shellfrag_warnings)

# Our velocity Verlet step against LAMMPS's on the same network (runs `lmp` when installed and
# prints the ratio; plain main; issue: five times LAMMPS per step).
add_executable(bench_lammps_ratio lammps_ratio_bench.cpp)
target_link_libraries(bench_lammps_ratio PRIVATE shellfrag_sim shellfrag_warnings)
