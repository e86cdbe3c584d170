/**
 * @class   vtkOFFMeshReader
 * @brief   Reads Object File Format (.off) meshes into vtkPolyData.
 *
 * Points are double precision; faces become polygons as written (triangles stay triangles). COFF vertex colours
 * and per-face colours become the point / cell array "Colors" (unsigned char; values written in 0..1 are scaled
 * to 0..255). A malformed file (truncated, lying counts, bad indices) is reported through vtkErrorMacro with the
 * line number, and the output is empty. The parser lives in Algorithms/OffFormat.h.
 */
#ifndef vtkOFFMeshReader_h
#define vtkOFFMeshReader_h

#include "vtkLaplacianPyramidFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class VTKLAPLACIANPYRAMIDFILTERS_EXPORT vtkOFFMeshReader : public vtkPolyDataAlgorithm
{
public:
  static vtkOFFMeshReader* New();
  vtkTypeMacro(vtkOFFMeshReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The .off file to read.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  /// 1 when the file starts like an OFF file (used by ParaView to pick the reader), 0 otherwise.
  static int CanReadFile(const char* fileName);

protected:
  vtkOFFMeshReader();
  ~vtkOFFMeshReader() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;

private:
  vtkOFFMeshReader(const vtkOFFMeshReader&) = delete;
  void operator=(const vtkOFFMeshReader&) = delete;
};

#endif
