/**
 * @class   vtkExpatSafeXMLPolyDataReader
 * @brief   vtkXMLPolyDataReader that reads appended-data .vtp files under every libexpat 2.5 of Debian 12.
 *
 * Debian's security update of libexpat1 (2.5.0-1+deb12u2 and later) defers the parsing of large tokens
 * (CVE-2023-52425). VTK 9.1–9.2.6's XML parser stops expat where the `<AppendedData>` section starts and reads the
 * data itself; with the deferral expat has not yet reported that element when the raw bytes reach it, and every
 * appended file (VTK's default output, ParaView's saves) fails with "not well-formed (invalid token)". This reader
 * turns the deferral off on its parser where the loaded libexpat has `XML_SetReparseDeferralEnabled` (found at run
 * time: deb12u1 does not export it, and needs nothing), as later VTK releases do. Everything else is
 * vtkXMLPolyDataReader's.
 */
#ifndef vtkExpatSafeXMLPolyDataReader_h
#define vtkExpatSafeXMLPolyDataReader_h

#include "vtkLaplacianPyramidFiltersModule.h"
#include "vtkXMLPolyDataReader.h"

class VTKLAPLACIANPYRAMIDFILTERS_EXPORT vtkExpatSafeXMLPolyDataReader : public vtkXMLPolyDataReader
{
public:
  static vtkExpatSafeXMLPolyDataReader* New();
  vtkTypeMacro(vtkExpatSafeXMLPolyDataReader, vtkXMLPolyDataReader);

  /// 1 when the loaded libexpat defers large tokens and this reader turns that off, 0 when it has no deferral.
  static int GetReparseDeferralDisabled();

protected:
  vtkExpatSafeXMLPolyDataReader() = default;
  ~vtkExpatSafeXMLPolyDataReader() override = default;

  void CreateXMLParser() override;

private:
  vtkExpatSafeXMLPolyDataReader(const vtkExpatSafeXMLPolyDataReader&) = delete;
  void operator=(const vtkExpatSafeXMLPolyDataReader&) = delete;
};

#endif
