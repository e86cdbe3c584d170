paraview_add_plugin(LaplacianPyramid
  VERSION            "${PROJECT_VERSION}"
  MODULES            LaplacianPyramid::Filters
  SERVER_MANAGER_XML LaplacianPyramid.xml)
