# shellfrag_sim: the shell DEM (mesh with CGAL, model, integrators, fragments, run files).
# Only the mesh code (shell_mesh.cpp) sees CGAL; Eigen for the stability estimate; OpenMP
# (libgomp) across springs and nodes with deterministic reductions.
find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)

add_library(shellfrag_sim
  src/fragments.cpp
  src/gear_integrator.cpp
  src/integrator.cpp
  src/run_file.cpp
  src/scene.cpp
  src/shell_mesh.cpp
  src/shell_model.cpp
  src/simulation.cpp
  src/sphere_points.cpp
  src/stability.cpp
  src/velocity_verlet.cpp)
target_include_directories(shellfrag_sim PUBLIC include)
target_link_libraries(shellfrag_sim PUBLIC shellfrag_compare shellfrag_core
                      PRIVATE Eigen3::Eigen OpenMP::OpenMP_CXX shellfrag_warnings)
# CGAL for the mesh file only.
set_source_files_properties(src/shell_mesh.cpp PROPERTIES COMPILE_OPTIONS "-frounding-math")
target_link_libraries(shellfrag_sim PRIVATE CGAL::CGAL)
