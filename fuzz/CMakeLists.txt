# libFuzzer harnesses of the readers that take files from users (see scripts/fuzz.sh).
# Each harness links libFuzzer's main; the libraries under test are built with
# -fsanitize=fuzzer-no-link (coverage) plus ASan and UBSan by the top-level SHELLFRAG_FUZZ.
function(shellfrag_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} shellfrag_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  list(APPEND shellfrag_fuzzers ${name})
  set(shellfrag_fuzzers ${shellfrag_fuzzers} PARENT_SCOPE)
endfunction()

shellfrag_fuzzer(fuzz_config LIBS shellfrag_core)
shellfrag_fuzzer(fuzz_mass_sample_text LIBS shellfrag_compare)
shellfrag_fuzzer(fuzz_mass_sample_hdf5 LIBS shellfrag_compare)
shellfrag_fuzzer(fuzz_image LIBS shellfrag_imaging)
find_package(HDF5 REQUIRED COMPONENTS C)  # the harness counts the HDF5 objects left open
target_include_directories(fuzz_mass_sample_hdf5 SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(fuzz_mass_sample_hdf5 PRIVATE ${HDF5_C_LIBRARIES})
# Replays the inputs on which libhdf5 itself failed through the public (isolated) reader.
add_executable(contained_read contained_read.cpp)
target_link_libraries(contained_read PRIVATE shellfrag_compare shellfrag_warnings)
list(APPEND shellfrag_fuzzers contained_read)
add_custom_target(fuzzers DEPENDS ${shellfrag_fuzzers})

# The seed images of fuzz_image (an ordinary program: scripts/fuzz.sh --make-seeds runs it).
find_package(OpenCVImaging REQUIRED)
add_executable(make_image_seeds make_image_seeds.cpp)
target_link_libraries(make_image_seeds PRIVATE OpenCVImaging::OpenCVImaging)
target_include_directories(make_image_seeds SYSTEM PRIVATE ${OpenCVImaging_INCLUDE_DIR})
