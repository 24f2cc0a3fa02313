# shellfrag_compare: the fragment-mass sample and its formats (HDF5 through io/, text, CSV);
# the statistics (GSL): log binning, power-law fits, bootstrap, likelihood-ratio and two-sample
# tests, moments. The only module that sees GSL.
find_package(GSL REQUIRED)

add_library(shellfrag_compare
  src/bounded_power_law.cpp
  src/control_averages.cpp
  src/critical_point.cpp
  src/critical_point_bootstrap.cpp
  src/cutoff_power_law.cpp
  src/data_collapse.cpp
  src/estimator_json.cpp
  src/estimator_table.cpp
  src/fragment_moments.cpp
  src/gsl_support.cpp
  src/mass_range.cpp
  src/mass_sample.cpp
  src/mass_sample_hdf5.cpp
  src/mass_sample_io.cpp
  src/log_binned_line.cpp
  src/log_binning.cpp
  src/ls_range.cpp
  src/normal_quantile.cpp
  src/mass_sample_text.cpp
  src/power_law_bootstrap.cpp
  src/power_law_fit.cpp
  src/random_masses.cpp
  src/realization_jumps.cpp
  src/sample_conversion.cpp
  src/sample_set_fit.cpp
  src/sample_set_fit_json.cpp
  src/sample_set_fit_text.cpp
  src/two_sample_json.cpp
  src/two_sample_test.cpp
  src/vuong_test.cpp)
target_include_directories(shellfrag_compare PUBLIC include)
target_include_directories(shellfrag_compare SYSTEM PRIVATE ${GSL_INCLUDE_DIRS})
find_package(Threads REQUIRED)
target_link_libraries(shellfrag_compare PUBLIC shellfrag_io shellfrag_core Threads::Threads PRIVATE GSL::gsl shellfrag_warnings)
