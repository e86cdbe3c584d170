# The VTK module of the best view: the filter and its offscreen ID-buffer renderer. Apart from the analysis filters
# (Filters/) so that only a program that asks for best views links OpenGL.
vtk_module_add_module(LaplacianPyramid::BestView
  CLASSES
    vtkBestViewSelector
  SOURCES
    lpsIdBufferRenderer.cxx
    lpsViewSearch.cxx
  PRIVATE_HEADERS
    lpsIdBufferRenderer.h
    lpsViewSearch.h)
vtk_module_link(LaplacianPyramid::BestView PRIVATE LaplacianPyramid::Core)
