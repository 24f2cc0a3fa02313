# shellfrag_io: the HDF5 layer (RAII handles over the C API, files, groups, datasets,
# attributes) that every module's files go through, and the forked child in which untrusted
# files are read. The only module that sees hdf5.h.
find_package(HDF5 REQUIRED COMPONENTS C)

add_library(shellfrag_io
  src/h5.cpp
  src/h5_global_heap.cpp
  src/isolated_call.cpp)
target_include_directories(shellfrag_io PUBLIC include)
target_include_directories(shellfrag_io SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(shellfrag_io PRIVATE ${HDF5_DEFINITIONS})
target_link_libraries(shellfrag_io PUBLIC shellfrag_core PRIVATE ${HDF5_C_LIBRARIES} shellfrag_warnings)
