// Helpers of the filter tests: capturing VTK's messages, reading the bundled meshes.
#pragma once

#include "vtkOFFMeshReader.h"

#include <vtkPolyData.h>

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkObject.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

/// A bundled mesh of Testing/Data, read with the OFF reader (a deep copy: the reader can go).
inline vtkSmartPointer<vtkPolyData> readBundled(const std::string& name)
{
  auto reader = vtkSmartPointer<vtkOFFMeshReader>::New();
  reader->SetFileName((std::string(LPS_TEST_DATA) + "/" + name).c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(reader->GetOutput());
  return mesh;
}

/// Captures the errors and warnings a VTK object raises, so that tests can assert on them (and keep the log clean).
class MessageCatcher
{
public:
  explicit MessageCatcher(vtkObject* watched)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback([](vtkObject*, unsigned long event, void* self, void* text) {
      auto* catcher = static_cast<MessageCatcher*>(self);
      (event == vtkCommand::ErrorEvent ? catcher->Errors : catcher->Warnings)
        .emplace_back(text ? static_cast<const char*>(text) : "");
    });
    watched->AddObserver(vtkCommand::ErrorEvent, this->Callback);
    watched->AddObserver(vtkCommand::WarningEvent, this->Callback);
  }

  bool errorContains(const std::string& part) const { return contains(this->Errors, part); }
  bool warningContains(const std::string& part) const { return contains(this->Warnings, part); }

  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;

private:
  static bool contains(const std::vector<std::string>& messages, const std::string& part)
  {
    for (const std::string& m : messages)
    {
      if (m.find(part) != std::string::npos)
      {
        return true;
      }
    }
    return false;
  }

  vtkSmartPointer<vtkCallbackCommand> Callback = vtkSmartPointer<vtkCallbackCommand>::New();
};

/// Sets the filter's AbortExecute at its first progress report above `after` and counts the reports that follow,
/// the executive's closing report of 1 aside: a filter that stops promptly leaves EventsAfterAbort at 0.
class AbortOnProgress
{
public:
  AbortOnProgress(vtkAlgorithm* filter, double after)
    : After(after)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback([](vtkObject* caller, unsigned long, void* self, void* progress) {
      auto* probe = static_cast<AbortOnProgress*>(self);
      const double fraction = *static_cast<double*>(progress);
      if (probe->Aborted)
      {
        probe->EventsAfterAbort += fraction < 1.0;
      }
      else if (fraction > probe->After)
      {
        static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
        probe->Aborted = true;
      }
    });
    filter->AddObserver(vtkCommand::ProgressEvent, this->Callback);
  }
  AbortOnProgress(const AbortOnProgress&) = delete;
  AbortOnProgress& operator=(const AbortOnProgress&) = delete;

  bool Aborted = false;
  int EventsAfterAbort = 0;

private:
  double After;
  vtkSmartPointer<vtkCallbackCommand> Callback = vtkSmartPointer<vtkCallbackCommand>::New();
};
