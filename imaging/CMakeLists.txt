# shellfrag_imaging: scans -> fragment masses. The only module that sees OpenCV.
find_package(OpenCVImaging REQUIRED)

add_library(shellfrag_imaging
  src/grey_image.cpp
  src/image_resolution.cpp
  src/image_layout.cpp
  src/image_inputs.cpp
  src/scan_settings.cpp
  src/scan_overrides.cpp
  src/scan_to_files.cpp
  src/threshold.cpp
  src/illumination.cpp
  src/square_filter.cpp
  src/foreground_mask.cpp
  src/labelling.cpp
  src/object_measure.cpp
  src/split_touching.cpp
  src/scan_image.cpp
  src/scan_summary.cpp
  src/overlay.cpp
  src/experiment.cpp
  src/experiment_metadata.cpp
  src/experiment_file.cpp
  src/shell_geometry.cpp
  src/flat_pieces.cpp
  src/page_layout.cpp
  src/scanner_noise.cpp
  src/render_scan.cpp
  src/render_scan_files.cpp
  src/scan_truth.cpp
  src/thumbnail.cpp)
target_include_directories(shellfrag_imaging PUBLIC include)
target_link_libraries(shellfrag_imaging PUBLIC shellfrag_compare shellfrag_io shellfrag_core
                      PRIVATE OpenCVImaging::OpenCVImaging shellfrag_warnings)
target_include_directories(shellfrag_imaging SYSTEM PRIVATE ${OpenCVImaging_INCLUDE_DIR})
