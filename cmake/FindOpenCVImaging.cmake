# Finds the three OpenCV modules imaging/ uses (core, imgproc, imgcodecs) and defines the
# imported target OpenCVImaging::OpenCVImaging.
# Why not find_package(OpenCV): Debian ships OpenCVConfig.cmake only in libopencv-dev, which
# depends on every OpenCV module (about 210 packages); the per-module -dev packages are enough.
find_path(OpenCVImaging_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4)
foreach(module core imgproc imgcodecs)
  find_library(OpenCVImaging_${module}_LIBRARY opencv_${module})
  list(APPEND OpenCVImaging_LIBRARIES ${OpenCVImaging_${module}_LIBRARY})
endforeach()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(OpenCVImaging REQUIRED_VARS OpenCVImaging_INCLUDE_DIR
  OpenCVImaging_core_LIBRARY OpenCVImaging_imgproc_LIBRARY OpenCVImaging_imgcodecs_LIBRARY)
if(OpenCVImaging_FOUND AND NOT TARGET OpenCVImaging::OpenCVImaging)
  add_library(OpenCVImaging::OpenCVImaging INTERFACE IMPORTED)
  set_target_properties(OpenCVImaging::OpenCVImaging PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OpenCVImaging_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${OpenCVImaging_LIBRARIES}")
endif()
mark_as_advanced(OpenCVImaging_INCLUDE_DIR)
