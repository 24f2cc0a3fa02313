# shellfrag_sweep: load sweeps (grid of P0 or E0 times seeds) over local threads, shards and,
# optionally, MPI ranks. Only this module sees mpi.h (src/mpi_farm.cpp).
find_package(Threads REQUIRED)
find_package(MPI COMPONENTS C QUIET)
option(SHELLFRAG_WITH_MPI "Farm sweep tasks over MPI ranks (shellfrag sweep --mpi)" ${MPI_C_FOUND})
if(SHELLFRAG_WITH_MPI AND NOT MPI_C_FOUND)
  message(FATAL_ERROR "SHELLFRAG_WITH_MPI=ON but no MPI C library was found (Debian: libopenmpi-dev)")
endif()

add_library(shellfrag_sweep
  src/criticality_analysis.cpp
  src/criticality_json.cpp
  src/criticality_options_check.cpp
  src/criticality_text.cpp
  src/job_count.cpp
  src/sweep_results.cpp
  src/sweep_runner.cpp
  src/sweep_spec.cpp
  src/sweep_summary_text.cpp
  src/sweep_task.cpp
  src/task_line.cpp
  $<IF:$<BOOL:${SHELLFRAG_WITH_MPI}>,src/mpi_farm.cpp,src/mpi_unavailable.cpp>)
target_include_directories(shellfrag_sweep PUBLIC include)
target_link_libraries(shellfrag_sweep PUBLIC shellfrag_sim shellfrag_compare shellfrag_io shellfrag_core
                      PRIVATE shellfrag_warnings Threads::Threads)
if(SHELLFRAG_WITH_MPI)
  target_link_libraries(shellfrag_sweep PRIVATE MPI::MPI_C)
  # The C API only: mpi.h seen from C++ would pull in the deprecated C++ bindings (libmpi_cxx).
  target_compile_definitions(shellfrag_sweep PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
endif()
message(STATUS "shellfrag sweep: MPI ${SHELLFRAG_WITH_MPI}")
