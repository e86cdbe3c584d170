#include "lpsSharedOperators.h"

#include <vtkInformation.h>
#include <vtkInformationObjectBaseKey.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

namespace lps
{
namespace adapters
{
namespace
{
/// The operators and the geometry they were built on, as a VTK object an information key can hold.
class RobustOperatorsHolder : public vtkObject
{
public:
  static RobustOperatorsHolder* New();
  vtkTypeMacro(RobustOperatorsHolder, vtkObject);

  std::shared_ptr<const RobustOperators> Operators;
  GeometryKey Key;

protected:
  RobustOperatorsHolder() = default;
  ~RobustOperatorsHolder() override = default;

private:
  RobustOperatorsHolder(const RobustOperatorsHolder&) = delete;
  void operator=(const RobustOperatorsHolder&) = delete;
};
vtkStandardNewMacro(RobustOperatorsHolder);

vtkInformationObjectBaseKey* robustOperatorsKey()
{
  // Owned and freed at exit by VTK's key manager, as the keys of vtkInformationKeyMacro are.
  static vtkInformationObjectBaseKey* key =
    new vtkInformationObjectBaseKey("LPS_ROBUST_OPERATORS", "lpsSharedOperators");
  return key;
}
} // namespace

void attachRobustOperators(
  vtkPolyData* output, std::shared_ptr<const RobustOperators> operators, const GeometryKey& key)
{
  vtkNew<RobustOperatorsHolder> holder;
  holder->Operators = std::move(operators);
  holder->Key = key;
  output->GetInformation()->Set(robustOperatorsKey(), holder);
}

void detachRobustOperators(vtkPolyData* output)
{
  output->GetInformation()->Remove(robustOperatorsKey());
}

std::shared_ptr<const RobustOperators> attachedRobustOperators(vtkPolyData* input)
{
  auto* holder = RobustOperatorsHolder::SafeDownCast(input->GetInformation()->Get(robustOperatorsKey()));
  if (!holder || !holder->Operators || !(holder->Key == GeometryKey(input)))
  {
    return nullptr;
  }
  return holder->Operators;
}

} // namespace adapters
} // namespace lps
