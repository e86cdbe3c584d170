/**
 * @class   vtkMeshFileReader
 * @brief   Reads a surface mesh by its extension (.off .ply .obj .stl .vtk .vtp), checking PLY and STL files first.
 *
 * VTK 9.2's vtkPLYReader trusts a PLY header's counts and aborts the process on a truncated binary file, and
 * vtkSTLReader reads a cut binary STL without a word. This reader runs lps::checkMeshFile
 * (Algorithms/MeshFileCheck.h) on .ply and .stl files before handing them to VTK's reader, so a broken file is
 * one vtkErrorMacro line saying what is wrong, and an empty output, in Python as on the command line. The other
 * formats go to vtkOFFMeshReader, vtkOBJReader, vtkPolyDataReader and vtkExpatSafeXMLPolyDataReader (which reads
 * appended .vtp files under Debian's current libexpat as well); their errors are reported as this reader's.
 */
#ifndef vtkMeshFileReader_h
#define vtkMeshFileReader_h

#include "vtkLaplacianPyramidFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class VTKLAPLACIANPYRAMIDFILTERS_EXPORT vtkMeshFileReader : public vtkPolyDataAlgorithm
{
public:
  static vtkMeshFileReader* New();
  vtkTypeMacro(vtkMeshFileReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The mesh file to read; its extension (any case) picks the format.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  /// 1 when the extension is one this reader takes, 0 otherwise.
  static int CanReadFile(const char* fileName);

protected:
  vtkMeshFileReader();
  ~vtkMeshFileReader() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;

private:
  vtkMeshFileReader(const vtkMeshFileReader&) = delete;
  void operator=(const vtkMeshFileReader&) = delete;
};

#endif
