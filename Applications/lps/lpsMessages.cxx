#include "lpsMessages.h"

#include <vtkLogger.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>

#include <cctype>
#include <iostream>

namespace lps
{
namespace cli
{
namespace
{
class CommandLineOutputWindow : public vtkOutputWindow
{
public:
  static CommandLineOutputWindow* New();
  vtkTypeMacro(CommandLineOutputWindow, vtkOutputWindow);

  void DisplayText(const char* text) override { std::cerr << (text ? text : "") << "\n"; }
  void DisplayErrorText(const char* text) override { this->show("error", text); }
  void DisplayWarningText(const char* text) override { this->show("warning", text); }
  void DisplayGenericWarningText(const char* text) override { this->show("warning", text); }
  void DisplayDebugText(const char*) override {}

private:
  void show(const char* kind, const char* text)
  {
    const std::string message = shortMessage(text);
    if (message.find("returned failure for request") == std::string::npos)
    {
      std::cerr << "lps: " << kind << ": " << message << "\n";
    }
  }
};
vtkStandardNewMacro(CommandLineOutputWindow);
} // namespace

void installCommandLineOutputWindow()
{
  vtkOutputWindow::SetInstance(vtkSmartPointer<CommandLineOutputWindow>::New());
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF); // the window above says it once, briefly
}

std::string shortMessage(const char* text)
{
  std::string message = text ? text : "";
  const std::size_t cut = message.find("): ");
  if (cut != std::string::npos)
  {
    message = message.substr(cut + 3);
  }
  while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back())))
  {
    message.pop_back();
  }
  return message;
}

} // namespace cli
} // namespace lps
