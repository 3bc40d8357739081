# The Python package's extension module, revolver._revolver (docs/python.md): pybind11 (Debian's
# pybind11-dev) over the driver, the platform and the CLI's scene code. Built beside the rest into
# build/python/revolver with the package's Python files, so the tests import the build's own copy
# (PYTHONPATH=build/python); `pip install host/python` (scikit-build-core) installs it.
pybind11_add_module(revolver_python MODULE NO_EXTRAS src/module.cpp src/driver_types.cpp
    src/device_binding.cpp src/driver_checks.cpp src/scene_binding.cpp
    src/image_binding.cpp)
target_link_libraries(revolver_python PRIVATE revolver_frontend revolver_warnings)
set(revolver_python_dir ${PROJECT_BINARY_DIR}/python/revolver)
set_target_properties(revolver_python PROPERTIES OUTPUT_NAME _revolver
    LIBRARY_OUTPUT_DIRECTORY ${revolver_python_dir})
# The package's Python files, copied next to the module whenever they change.
file(GLOB revolver_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/revolver/*.py
    ${CMAKE_CURRENT_SOURCE_DIR}/revolver/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/revolver/py.typed)
set(revolver_python_copies)
foreach(source IN LISTS revolver_python_sources)
    get_filename_component(name ${source} NAME)
    add_custom_command(OUTPUT ${revolver_python_dir}/${name}
        COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${revolver_python_dir}/${name}
        DEPENDS ${source})
    list(APPEND revolver_python_copies ${revolver_python_dir}/${name})
endforeach()
add_custom_target(revolver_python_files ALL DEPENDS ${revolver_python_copies})
add_dependencies(revolver_python revolver_python_files)
# The wheel (scikit-build-core): the module into the package; its Python files come from
# host/python/revolver (wheel.packages).
install(TARGETS revolver_python LIBRARY DESTINATION revolver COMPONENT python EXCLUDE_FROM_ALL)
