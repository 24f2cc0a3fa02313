# The Python module `shellfrag` (pybind11): the extension shellfrag._core, built from the same
# libraries as the command, and the package around it, assembled in build/python/shellfrag so
# that PYTHONPATH=build/python (or the .pth file scripts/setup.sh installs) imports it.
# Debian's interpreter, whose packages (python3-numpy, python3-pytest) setup installs: a python3
# earlier on PATH (pyenv, conda) would not see them. -DPython3_EXECUTABLE=... chooses another.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 REQUIRED CONFIG)

set(SHELLFRAG_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "Where the Python package is assembled")
set(SHELLFRAG_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "The interpreter the module is built for")
# NO_EXTRAS: no link-time optimisation (a serial LTO link of the whole toolkit, and its warning).
pybind11_add_module(shellfrag_python NO_EXTRAS
  src/module.cpp
  src/fit_binding.cpp
  src/scan_binding.cpp
  src/simulate_binding.cpp
  src/file_readers_binding.cpp
  src/match_binding.cpp)
target_link_libraries(shellfrag_python PRIVATE shellfrag_report shellfrag_match shellfrag_compare shellfrag_sim shellfrag_imaging
                      shellfrag_core shellfrag_warnings)
set_target_properties(shellfrag_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${SHELLFRAG_PYTHON_DIR}/shellfrag)
# The pure-Python part of the package, copied beside the extension (reconfigured when edited).
configure_file(shellfrag/__init__.py ${SHELLFRAG_PYTHON_DIR}/shellfrag/__init__.py COPYONLY)
