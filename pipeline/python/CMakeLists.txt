# The Python module `symremesh` (docs/python.md): the package folder symremesh/ (pure Python API,
# stub) plus the compiled _symremesh, laid out in the build tree as installed, so that tests import
# it with PYTHONPATH=<build>/pipeline/python.
pybind11_add_module(_symremesh MODULE src/module.cpp src/calls.cpp)
target_link_libraries(_symremesh PRIVATE symremesh_pipeline symremesh_flags)
set(SYMREMESH_PYTHON_PACKAGE ${CMAKE_CURRENT_BINARY_DIR}/symremesh)
# $ORIGIN: the add-on zip bundles the shared libraries it needs beside the module (scripts/make-blender-addon).
set_target_properties(_symremesh PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SYMREMESH_PYTHON_PACKAGE}
                                            INSTALL_RPATH "$ORIGIN" BUILD_RPATH "$ORIGIN")
set(SYMREMESH_PYTHON_FILES __init__.py __init__.pyi batch.py py.typed)
foreach(f ${SYMREMESH_PYTHON_FILES})
  configure_file(symremesh/${f} ${SYMREMESH_PYTHON_PACKAGE}/${f} COPYONLY)
endforeach()

set(SYMREMESH_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where cmake --install puts the package symremesh (relative to the prefix)")
install(TARGETS _symremesh LIBRARY DESTINATION ${SYMREMESH_PYTHON_INSTALL_DIR}/symremesh)
list(TRANSFORM SYMREMESH_PYTHON_FILES PREPEND symremesh/)
install(FILES ${SYMREMESH_PYTHON_FILES} DESTINATION ${SYMREMESH_PYTHON_INSTALL_DIR}/symremesh)
# DT_RPATH, not RUNPATH: it also serves the bundled libraries' own dependencies.
target_link_options(_symremesh PRIVATE -Wl,--disable-new-dtags)
