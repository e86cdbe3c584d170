// The project's one thread policy (vtkLaplacianPyramidThreading), which the plugin, `import lps` and the CLI apply.
#include "vtkLaplacianPyramidThreading.h"

#include <vtkSMPTools.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace
{

TEST(vtkLaplacianPyramidThreading, EveryCoreUnlessTheUserChoseABackendOrThisIsOneOfSeveralMpiRanks)
{
  for (const char* name : { "VTK_SMP_BACKEND_IN_USE", "OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "MPI_LOCALNRANKS" })
  {
    ::unsetenv(name);
  }
  vtkSMPTools::SetBackend("Sequential");
  ::setenv("VTK_SMP_BACKEND_IN_USE", "Sequential", 1);
  EXPECT_FALSE(vtkLaplacianPyramidThreading::UseEveryCoreByDefault());
  EXPECT_EQ(std::string(vtkSMPTools::GetBackend()), "Sequential") << "the user's choice stands";
  ::unsetenv("VTK_SMP_BACKEND_IN_USE");

  for (const char* rankCount : { "OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "MPI_LOCALNRANKS" })
  {
    ::setenv(rankCount, "2", 1);
    EXPECT_TRUE(vtkLaplacianPyramidThreading::IsOneOfSeveralMpiProcesses()) << rankCount;
    EXPECT_FALSE(vtkLaplacianPyramidThreading::UseEveryCoreByDefault()) << rankCount;
    EXPECT_EQ(std::string(vtkSMPTools::GetBackend()), "Sequential") << "one thread per rank";
    ::setenv(rankCount, "1", 1); // a single rank is not several
    EXPECT_FALSE(vtkLaplacianPyramidThreading::IsOneOfSeveralMpiProcesses()) << rankCount;
    ::unsetenv(rankCount);
  }

  EXPECT_TRUE(vtkLaplacianPyramidThreading::UseEveryCoreByDefault());
  EXPECT_EQ(std::string(vtkSMPTools::GetBackend()), "STDThread");
}

} // namespace
