# The module's tests, added by vtk_module_build (ENABLE_TESTS) as VTK adds its own.
add_subdirectory(Cxx)
