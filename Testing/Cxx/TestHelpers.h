// Small helpers shared by the GoogleTest files.
#ifndef pcc_TestHelpers_h
#define pcc_TestHelpers_h

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkObject.h"

namespace pcc::testing
{

/// Counts the ErrorEvents (or other events, e.g. WarningEvent) of one VTK object, which also
/// keeps them off the console.
struct ErrorCounter
{
  int Count = 0;
  vtkNew<vtkCallbackCommand> Command;
  explicit ErrorCounter(vtkObject* observed, unsigned long event = vtkCommand::ErrorEvent)
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback([](vtkObject*, unsigned long, void* self, void*)
      { ++static_cast<ErrorCounter*>(self)->Count; });
    observed->AddObserver(event, this->Command);
  }
};

} // namespace pcc::testing

#endif
