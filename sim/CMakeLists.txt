# shellfrag_sim: the shell DEM (mesh with CGAL, model, integrators, fragments, run files).
# Only the mesh code sees CGAL; Eigen for the stability estimate.
find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(shellfrag_sim
  src/sphere_points.cpp)
target_include_directories(shellfrag_sim PUBLIC include)
target_link_libraries(shellfrag_sim PUBLIC shellfrag_compare
                      PRIVATE CGAL::CGAL Eigen3::Eigen shellfrag_warnings)
