# The Python module: build/python/protean (import it with PYTHONPATH=build/python).
# No link-time optimisation (pybind11's default in a release build): one serial LTO link
# of the module costs the build more than it gives a module that calls into the libraries.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(protean_python MODULE module.cpp python_avoider.cpp csv_columns.cpp)
set_target_properties(protean_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/protean)
target_include_directories(protean_python PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(protean_python PRIVATE -O1)  # glue around the libraries, as the program's commands
target_link_libraries(protean_python PRIVATE protean_sim protean_render)
protean_target_defaults(protean_python)
# The package's Python side, next to the compiled part (copied again when it changes).
configure_file(protean/__init__.py ${CMAKE_BINARY_DIR}/python/protean/__init__.py COPYONLY)
# Which interpreter the compiled part is for, so that another one gets told what to do.
set(PROTEAN_PYTHON_VERSION "${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}")
configure_file(protean/_build_info.py.in ${CMAKE_BINARY_DIR}/python/protean/_build_info.py @ONLY)
foreach(file __main__.py _cli.py _program.py _plots.py _core.pyi py.typed)
  configure_file(protean/${file} ${CMAKE_BINARY_DIR}/python/protean/${file} COPYONLY)
endforeach()
