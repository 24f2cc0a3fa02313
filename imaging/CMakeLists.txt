# shellfrag_imaging: scans -> fragment masses. The only module that sees OpenCV.
find_package(OpenCVImaging REQUIRED)

add_library(shellfrag_imaging
  src/grey_image.cpp)
target_include_directories(shellfrag_imaging PUBLIC include)
target_link_libraries(shellfrag_imaging PUBLIC shellfrag_compare
                      PRIVATE OpenCVImaging::OpenCVImaging shellfrag_warnings)
target_include_directories(shellfrag_imaging SYSTEM PRIVATE ${OpenCVImaging_INCLUDE_DIR})
