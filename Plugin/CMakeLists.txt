paraview_add_plugin(LaplacianPyramid
  VERSION            "${PROJECT_VERSION}"
  MODULES            LaplacianPyramid::Filters LaplacianPyramid::BestView
  SOURCES            lpsParaViewDefaults.cxx
  SERVER_MANAGER_XML LaplacianPyramid.xml)
target_link_libraries(LaplacianPyramid PRIVATE ParaView::RemotingServerManager VTK::CommonCore LaplacianPyramid::Core)
