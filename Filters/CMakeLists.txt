# The VTK module of the analysis: thin vtkPolyDataAlgorithm adapters over Algorithms, and the mesh readers. No
# display library: the best view, which renders, is the module in BestView/.
vtk_module_add_module(LaplacianPyramid::Filters
  CLASSES
    vtkContextSignature
    vtkExpatSafeXMLPolyDataReader
    vtkFastXMLPolyDataWriter
    vtkHeatKernelSignature
    vtkLabelSwopSegmentation
    vtkLaplacianPyramidSignature
    vtkLaplacianPyramidThreading
    vtkMeshFileReader
    vtkOFFMeshReader
    vtkSignatureCurves
    vtkSignatureMatcher
    vtkSpectralSignatureFilter
    vtkWaveKernelSignature
  SOURCES
    lpsDistributedSurface.cxx
    lpsSharedOperators.cxx
    lpsVTKMeshConversion.cxx
    lpsVTKSelection.cxx
    lpsVTPWriter.cxx
  PRIVATE_HEADERS
    lpsDistributedSurface.h
    lpsSharedOperators.h
    lpsVTKMeshConversion.h
    lpsVTKSelection.h
    lpsVTPWriter.h)
vtk_module_link(LaplacianPyramid::Filters PRIVATE LaplacianPyramid::Core ${CMAKE_DL_LIBS})
