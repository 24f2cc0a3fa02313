# shellfrag_sim: the shell DEM (mesh with CGAL, model, integrators, fragments, run files).
# Only the mesh code (shell_mesh.cpp) sees CGAL; Eigen for the stability estimate; OpenMP
# (libgomp) across springs and nodes with deterministic reductions.
find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)

# The mesh file alone sees CGAL: CGAL::CGAL carries -frounding-math as a usage requirement,
# which linked to the whole library would also compile the step loop with it (no constant
# folding of floating-point expressions).
add_library(shellfrag_sim_mesh OBJECT src/shell_mesh.cpp)
target_include_directories(shellfrag_sim_mesh PUBLIC include)
target_link_libraries(shellfrag_sim_mesh PRIVATE CGAL::CGAL shellfrag_core shellfrag_warnings)

add_library(shellfrag_sim
  $<TARGET_OBJECTS:shellfrag_sim_mesh>
  src/damping_law.cpp
  src/fragments.cpp
  src/gear_integrator.cpp
  src/integrator.cpp
  src/run_file.cpp
  src/scene.cpp
  src/shell_model.cpp
  src/simulation.cpp
  src/simulate_request.cpp
  src/sphere_points.cpp
  src/stability.cpp
  src/stop_rule.cpp
  src/velocity_verlet.cpp
  src/numerics_record.cpp
  src/numerics_scenes.cpp
  src/numerics_text.cpp
  src/work_precision.cpp)
target_include_directories(shellfrag_sim PUBLIC include)
target_link_libraries(shellfrag_sim PUBLIC shellfrag_compare shellfrag_io shellfrag_core
                      PRIVATE Eigen3::Eigen OpenMP::OpenMP_CXX shellfrag_warnings)
# CGAL's libraries (gmp, mpfr) without its compile options.
target_link_libraries(shellfrag_sim PRIVATE $<LINK_ONLY:CGAL::CGAL>)
# sqrt without errno: with errno, g++ guards every sqrt with a compare and a libm call, which
# keeps the spring loop scalar. We never read errno after math calls; results stay IEEE
# (no -ffast-math: no reassociation, so runs are reproducible bit for bit).
target_compile_options(shellfrag_sim PRIVATE -fno-math-errno)
# The angular pass's lanes (src/lanes.hpp) hold 32-byte vectors that the baseline build of a
# cloned function keeps in two SSE2 registers; g++ notes that passing such values by value
# would change the psABI, but they only pass between always-inlined helpers.
target_compile_options(shellfrag_sim PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-psabi>)
