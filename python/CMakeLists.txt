# The Python module (docs/python.md): suspopt/ with its compiled part _suspopt, laid out in the
# build tree as an importable package (PYTHONPATH=build/python) and installed into Python's
# dist-packages under the prefix. Debian's python3 (not whichever comes first on the PATH), as the
# tests use.
set(Python_EXECUTABLE /usr/bin/python3)
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG)
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "suspopt: no Python module (needs python3-dev and pybind11-dev)")
  set(SUSPOPT_PYTHON_BUILT OFF PARENT_SCOPE)
  return()
endif()
set(SUSPOPT_PYTHON_BUILT ON PARENT_SCOPE)

set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/suspopt)
pybind11_add_module(suspopt_python MODULE suspopt_module.cc usecase_bindings.cc
                    axle_bindings.cc problem_bindings.cc interruptible.cc arguments.cc)
set_target_properties(suspopt_python PROPERTIES OUTPUT_NAME _suspopt
                      LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_link_libraries(suspopt_python PRIVATE suspopt_usecases suspopt_bench suspopt_solvers suspopt_io)
suspopt_strict_warnings(suspopt_python)

configure_file(suspopt/__init__.py ${package_dir}/__init__.py @ONLY)
foreach(file __init__.pyi py.typed)
  configure_file(suspopt/${file} ${package_dir}/${file} COPYONLY)
endforeach()

set(SUSPOPT_PYTHON_INSTALL_DIR
    "${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the suspopt Python package, under the prefix")
install(TARGETS suspopt_python LIBRARY DESTINATION ${SUSPOPT_PYTHON_INSTALL_DIR}/suspopt)
install(FILES ${package_dir}/__init__.py ${package_dir}/__init__.pyi ${package_dir}/py.typed
        DESTINATION ${SUSPOPT_PYTHON_INSTALL_DIR}/suspopt)
