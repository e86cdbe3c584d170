# The command-line tool `lps` (build/bin/lps) and the image comparison used by the regression tests.
add_executable(lps
  Cxx/lps.cxx
  Cxx/lpsBestViewCommand.cxx
  Cxx/lpsEvaluateSegmentationCommand.cxx
  Cxx/lpsMeshIO.cxx
  Cxx/lpsMessages.cxx
  Cxx/lpsRender.cxx
  Cxx/lpsVTPWriter.cxx)
target_link_libraries(lps PRIVATE
  LaplacianPyramid::Filters
  LaplacianPyramid::Core # evaluate-segmentation calls the core metrics directly
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::FiltersCore VTK::IOXML VTK::IOLegacy VTK::IOPLY VTK::IOGeometry VTK::IOImage
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::RenderingAnnotation
  VTK::InteractionStyle)
target_compile_definitions(lps PRIVATE LPS_VERSION="${PROJECT_VERSION}")
vtk_module_autoinit(TARGETS lps MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
install(TARGETS lps RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
