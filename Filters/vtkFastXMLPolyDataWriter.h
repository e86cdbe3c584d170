/**
 * @class   vtkFastXMLPolyDataWriter
 * @brief   Writes a standard .vtp file fast: inline base64 binary data, encoded by blocks.
 *
 * vtkXMLPolyDataWriter spends most of its time in its byte-at-a-time base64 stream (2.7 s with LZ4, 14.6 s with
 * zlib for a 1M-vertex, 30-level signature). This writer encodes whole blocks (AVX2 where the CPU has it) and, on
 * Linux, writes a large file with direct I/O while the disk takes it fast; PortableIO (or another platform) writes
 * through a C stream instead. The file is a plain VTK XML PolyData file (format="binary", uncompressed, UInt64
 * headers) that vtkXMLPolyDataReader and ParaView read; its data sits inline, not appended, because VTK 9.1–9.2.6
 * cannot read appended data under Debian 12's current libexpat.
 *
 * Every numeric array in VTK's standard memory layout is written by this writer; an input holding anything else
 * (a string array, say) is written by vtkXMLPolyDataWriter instead (binary, LZ4), and UsedVTKWriter says so.
 * SinglePrecisionDescriptors writes the signature arrays of the project (IsDescriptorArray: LPS, LPSDelta,
 * ContextLPS, HKS, WKS, ContextHKS, ContextWKS) that are double as Float32: half the file. On Linux an existing
 * regular file of the user's own is replaced by a file written beside it and renamed when complete, so that a
 * failed write leaves it whole.
 */
#ifndef vtkFastXMLPolyDataWriter_h
#define vtkFastXMLPolyDataWriter_h

#include "vtkLaplacianPyramidFiltersModule.h"
#include "vtkWriter.h"

class vtkPolyData;

class VTKLAPLACIANPYRAMIDFILTERS_EXPORT vtkFastXMLPolyDataWriter : public vtkWriter
{
public:
  static vtkFastXMLPolyDataWriter* New();
  vtkTypeMacro(vtkFastXMLPolyDataWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to write (.vtp).
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// Double descriptor arrays (IsDescriptorArray) as Float32 (default off: every array as it is).
  vtkSetMacro(SinglePrecisionDescriptors, bool);
  vtkGetMacro(SinglePrecisionDescriptors, bool);
  vtkBooleanMacro(SinglePrecisionDescriptors, bool);
  ///@}

  ///@{
  /// Through a C stream, in place, without direct I/O (default off; always on off Linux).
  vtkSetMacro(PortableIO, bool);
  vtkGetMacro(PortableIO, bool);
  vtkBooleanMacro(PortableIO, bool);
  ///@}

  /// Whether the last Write fell back to vtkXMLPolyDataWriter (an array this writer does not encode).
  vtkGetMacro(UsedVTKWriter, bool);

  /// Is this one of the project's signature arrays, which SinglePrecisionDescriptors narrows?
  static bool IsDescriptorArray(const char* name);

protected:
  vtkFastXMLPolyDataWriter();
  ~vtkFastXMLPolyDataWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  char* FileName = nullptr;
  bool SinglePrecisionDescriptors = false;
  bool PortableIO = false;
  bool UsedVTKWriter = false;

private:
  vtkFastXMLPolyDataWriter(const vtkFastXMLPolyDataWriter&) = delete;
  void operator=(const vtkFastXMLPolyDataWriter&) = delete;
};

#endif
