#include "vtkExpatSafeXMLPolyDataReader.h"

#include <vtkObjectFactory.h>
#include <vtkXMLDataParser.h>

#include <dlfcn.h>

vtkStandardNewMacro(vtkExpatSafeXMLPolyDataReader);

namespace
{
// expat's XML_Bool XML_SetReparseDeferralEnabled(XML_Parser, XML_Bool), declared here because the headers of the
// build machine may predate it while the library loaded at run time has it.
using SetReparseDeferralEnabled = unsigned char (*)(void* parser, unsigned char enabled);

SetReparseDeferralEnabled findSetReparseDeferralEnabled()
{
  // The system libexpat (Debian's VTK and ParaView), or VTK's own mangled copy where VTK bundles it.
  for (const char* name : { "XML_SetReparseDeferralEnabled", "vtkexpat_XML_SetReparseDeferralEnabled" })
  {
    if (void* symbol = ::dlsym(RTLD_DEFAULT, name))
    {
      return reinterpret_cast<SetReparseDeferralEnabled>(symbol);
    }
  }
  return nullptr;
}

SetReparseDeferralEnabled setReparseDeferralEnabled()
{
  static const SetReparseDeferralEnabled found = findSetReparseDeferralEnabled();
  return found;
}

/// vtkXMLDataParser whose expat parser parses every buffer it is given at once.
class NoDeferralDataParser : public vtkXMLDataParser
{
public:
  static NoDeferralDataParser* New();
  vtkTypeMacro(NoDeferralDataParser, vtkXMLDataParser);

protected:
  int CreateParser() override
  {
    if (!this->Superclass::CreateParser())
    {
      return 0;
    }
    if (SetReparseDeferralEnabled set = setReparseDeferralEnabled())
    {
      set(this->Parser, 0);
    }
    return 1;
  }
};
vtkStandardNewMacro(NoDeferralDataParser);
} // namespace

int vtkExpatSafeXMLPolyDataReader::GetReparseDeferralDisabled()
{
  return setReparseDeferralEnabled() ? 1 : 0;
}

void vtkExpatSafeXMLPolyDataReader::CreateXMLParser()
{
  if (this->XMLParser)
  {
    this->DestroyXMLParser();
  }
  this->XMLParser = NoDeferralDataParser::New();
}
