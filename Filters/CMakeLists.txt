# The VTK module: thin vtkPolyDataAlgorithm adapters over Algorithms, and the OFF reader.
vtk_module_add_module(LaplacianPyramid::Filters
  CLASSES
    vtkBestViewSelector
    vtkContextSignature
    vtkExpatSafeXMLPolyDataReader
    vtkHeatKernelSignature
    vtkLabelSwopSegmentation
    vtkLaplacianPyramidSignature
    vtkMeshFileReader
    vtkOFFMeshReader
    vtkSignatureCurves
    vtkSignatureMatcher
    vtkSpectralSignatureFilter
    vtkWaveKernelSignature
  SOURCES
    lpsDistributedSurface.cxx
    lpsIdBufferRenderer.cxx
    lpsSharedOperators.cxx
    lpsVTKMeshConversion.cxx
    lpsVTKSelection.cxx
  PRIVATE_HEADERS
    lpsDistributedSurface.h
    lpsIdBufferRenderer.h
    lpsSharedOperators.h
    lpsVTKMeshConversion.h
    lpsVTKSelection.h)
vtk_module_link(LaplacianPyramid::Filters PRIVATE LaplacianPyramid::Core ${CMAKE_DL_LIBS})
