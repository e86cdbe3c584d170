# The command-line application `lps` (build/bin/lps): one file per command or shared step.
find_package(X11 REQUIRED)
add_executable(lps
  lps.cxx
  lpsBatchCommand.cxx
  lpsBatchFiles.cxx
  lpsBatchPipeline.cxx
  lpsBatchReport.cxx
  lpsBestViewCommand.cxx
  lpsChildProcess.cxx
  lpsContextCommand.cxx
  lpsCurveCommand.cxx
  lpsEvaluateSegmentationCommand.cxx
  lpsMatchCommand.cxx
  lpsMeshIO.cxx
  lpsMessages.cxx
  lpsOutputPaths.cxx
  lpsProgress.cxx
  lpsRankBarrier.cxx
  lpsRender.cxx
  lpsRenderCommand.cxx
  lpsSegmentCommand.cxx
  lpsSignatureCommand.cxx
  lpsSpectralCommands.cxx
  lpsSteps.cxx)
target_link_libraries(lps PRIVATE
  LaplacianPyramid::Filters LaplacianPyramid::BestView
  LaplacianPyramid::Core # evaluate-segmentation calls the core metrics directly
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::FiltersCore VTK::IOXML VTK::IOLegacy VTK::IOPLY VTK::IOGeometry VTK::IOImage
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::RenderingAnnotation
  VTK::InteractionStyle VTK::ChartsCore VTK::ViewsContext2D VTK::RenderingContextOpenGL2
  X11::X11) # the display check before any work (lpsRender.h)
target_compile_definitions(lps PRIVATE LPS_VERSION="${PROJECT_VERSION}")
vtk_module_autoinit(TARGETS lps MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingContextOpenGL2)
# The installed lps finds libvtkLaplacianPyramid{Filters,BestView} relative to itself, under any prefix (the plugin and the
# Python module get theirs from ParaView's and VTK's CMake functions; VTK's libraries are in the default path).
file(RELATIVE_PATH lps_bin_to_lib "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(lps PROPERTIES INSTALL_RPATH "$ORIGIN/${lps_bin_to_lib}")
install(TARGETS lps RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT runtime)
