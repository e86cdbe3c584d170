// What the plugin sets up when ParaView loads it: every core for the filters, and one distinct colour per
// segment for SegmentId. Both are defaults only: a user's own choice wins.
#include <vtkSMPTools.h>
#include <vtkSMSettings.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace
{
/// How many segment ids get their own colour (and a legend entry); higher ids show in the NaN colour.
constexpr int CategoricalSegments = 24;

/// A settings collection for the SegmentId colour map: categorical, ids 0..CategoricalSegments−1 annotated,
/// Tableau's 10 colours followed by their lighter variants, as lps segment --png draws them.
std::string segmentColourSettings()
{
  static const double palette[20][3] = { { 0.122, 0.467, 0.706 }, { 1.000, 0.498, 0.055 }, { 0.173, 0.627, 0.173 },
    { 0.839, 0.153, 0.157 }, { 0.580, 0.404, 0.741 }, { 0.549, 0.337, 0.294 }, { 0.890, 0.467, 0.761 },
    { 0.498, 0.498, 0.498 }, { 0.737, 0.741, 0.133 }, { 0.090, 0.745, 0.812 }, { 0.682, 0.780, 0.910 },
    { 1.000, 0.733, 0.471 }, { 0.596, 0.875, 0.541 }, { 1.000, 0.596, 0.588 }, { 0.773, 0.690, 0.835 },
    { 0.769, 0.612, 0.580 }, { 0.969, 0.714, 0.824 }, { 0.780, 0.780, 0.780 }, { 0.859, 0.859, 0.553 },
    { 0.620, 0.855, 0.898 } };
  std::string annotations, colours;
  for (int id = 0; id < CategoricalSegments; ++id)
  {
    const std::string value = std::to_string(id);
    annotations += (id ? ", " : "") + ("\"" + value + "\", \"" + value + "\"");
    const double* rgb = palette[id % 20];
    char colour[64];
    std::snprintf(colour, sizeof(colour), "%s%.3f, %.3f, %.3f", id ? ", " : "", rgb[0], rgb[1], rgb[2]);
    colours += colour;
  }
  return "{ \"array_lookup_tables\": { \"SegmentId\": { \"PVLookupTable\": { \"IndexedLookup\": 1, "
         "\"AnnotationsInitialized\": 1, "
         "\"Annotations\": [" +
    annotations + "], \"IndexedColors\": [" + colours + "] } } } }";
}

/// Is this one of several MPI processes (mpiexec sets these)? Each rank then already takes a core.
bool severalMpiProcesses()
{
  for (const char* name : { "OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "MPI_LOCALNRANKS" })
  {
    const char* value = std::getenv(name);
    if (value && std::atoi(value) > 1)
    {
      return true;
    }
  }
  return false;
}

struct PluginDefaults
{
  PluginDefaults()
  {
    // ParaView's VTK starts on the Sequential backend: one core. VTK_SMP_BACKEND_IN_USE is VTK's own way to
    // choose; when it is set, that choice stands.
    // Under mpiexec with several ranks it stays as it is: one thread per rank, so ranks do not oversubscribe.
    if (!std::getenv("VTK_SMP_BACKEND_IN_USE") && !severalMpiProcesses())
    {
      vtkSMPTools::SetBackend("STDThread");
    }
    // Below the user's and the site's settings (priority 0 is the lowest), never saved into them.
    if (vtkSMSettings* settings = vtkSMSettings::GetInstance())
    {
      settings->AddCollectionFromString(segmentColourSettings(), 0.0);
    }
  }
};

const PluginDefaults Defaults;
} // namespace
