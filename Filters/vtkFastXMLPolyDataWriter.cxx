#include "vtkFastXMLPolyDataWriter.h"

#include "lpsVTPWriter.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkFloatArray.h>
#include <vtkInformation.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstring>
#include <string>

vtkStandardNewMacro(vtkFastXMLPolyDataWriter);

vtkFastXMLPolyDataWriter::vtkFastXMLPolyDataWriter() = default;

vtkFastXMLPolyDataWriter::~vtkFastXMLPolyDataWriter()
{
  this->SetFileName(nullptr);
}

bool vtkFastXMLPolyDataWriter::IsDescriptorArray(const char* name)
{
  static const char* const descriptors[] = { "LPS", "LPSDelta", "ContextLPS", "HKS", "WKS", "ContextHKS",
    "ContextWKS" };
  for (const char* descriptor : descriptors)
  {
    if (name && std::strcmp(name, descriptor) == 0)
    {
      return true;
    }
  }
  return false;
}

int vtkFastXMLPolyDataWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

void vtkFastXMLPolyDataWriter::WriteData()
{
  this->UsedVTKWriter = false;
  vtkPolyData* mesh = vtkPolyData::SafeDownCast(this->GetInput());
  if (!mesh)
  {
    vtkErrorMacro("The input is not a vtkPolyData.");
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName: set the .vtp file to write.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return;
  }
  const bool single = this->SinglePrecisionDescriptors;
  const lps::adapters::SinglePrecision narrowed = [single](vtkDataArray* array) {
    return single && array && array->GetDataType() == VTK_DOUBLE && IsDescriptorArray(array->GetName());
  };
  std::string error;
  switch (lps::adapters::writeVTPFast(mesh, this->FileName, error, narrowed, this->PortableIO))
  {
    case lps::adapters::FastWrite::Written:
      return;
    case lps::adapters::FastWrite::Failed:
      vtkErrorMacro("Cannot write '" << this->FileName << "': " << error);
      this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
      return;
    case lps::adapters::FastWrite::Unsupported:
      break; // e.g. a string array: VTK's own writer below
  }
  this->UsedVTKWriter = true;
  auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  writer->SetFileName(this->FileName);
  writer->SetInputData(single ? lps::adapters::withFloatDescriptors(mesh).GetPointer() : mesh);
  // Inline binary data (base64), LZ4-compressed: the appended modes cannot be read under Debian 12's current
  // libexpat; zlib took 14.6 s for a 1M-vertex, 30-level signature where LZ4 takes 2.7 s.
  writer->SetDataModeToBinary();
  writer->SetCompressorTypeToLZ4();
  if (!writer->Write() || writer->GetErrorCode() != 0)
  {
    vtkErrorMacro("Cannot write '" << this->FileName << "'.");
    this->SetErrorCode(writer->GetErrorCode() ? writer->GetErrorCode() : vtkErrorCode::UnknownError);
  }
}

void vtkFastXMLPolyDataWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "SinglePrecisionDescriptors: " << this->SinglePrecisionDescriptors << "\n";
  os << indent << "PortableIO: " << this->PortableIO << "\n";
}
