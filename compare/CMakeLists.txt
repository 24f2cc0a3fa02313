# shellfrag_compare: the fragment-mass sample and its formats (HDF5 via the C API, text, CSV);
# later the statistics (GSL). The only module that sees hdf5.h and GSL.
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(GSL REQUIRED)

add_library(shellfrag_compare
  src/gsl_support.cpp
  src/h5.cpp
  src/mass_sample.cpp
  src/mass_sample_hdf5.cpp
  src/mass_sample_io.cpp
  src/mass_sample_text.cpp
  src/power_law_fit.cpp
  src/random_masses.cpp)
target_include_directories(shellfrag_compare PUBLIC include)
target_include_directories(shellfrag_compare SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS} ${GSL_INCLUDE_DIRS})
target_compile_definitions(shellfrag_compare PRIVATE ${HDF5_DEFINITIONS})
target_link_libraries(shellfrag_compare PUBLIC shellfrag_core PRIVATE ${HDF5_C_LIBRARIES} GSL::gsl shellfrag_warnings)
