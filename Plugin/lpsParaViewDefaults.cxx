// What the plugin sets up when ParaView loads it: every core for the filters, and one distinct colour per
// segment for SegmentId. Both are defaults only: a user's own choice wins.
#include "CategoricalPalette.h"

#include "vtkLaplacianPyramidThreading.h"

#include <vtkSMSettings.h>

#include <cstdio>
#include <string>

namespace
{
/// How many segment ids get their own colour (and a legend entry); higher ids show in the NaN colour.
constexpr int CategoricalSegments = 24;

/// A settings collection for the colour maps of the plugin's arrays. SegmentId: categorical, ids
/// 0..CategoricalSegments−1 annotated until the first Apply, then the ids present,
/// the project's categorical palette (CategoricalPalette.h), as lps segment --png draws them.
std::string segmentColourSettings()
{
  std::string annotations, colours;
  for (int id = 0; id < CategoricalSegments; ++id)
  {
    const std::string value = std::to_string(id);
    annotations += (id ? ", " : "") + ("\"" + value + "\", \"" + value + "\"");
    const double* rgb = lps::categoricalColor(id);
    char colour[64];
    std::snprintf(colour, sizeof(colour), "%s%.3f, %.3f, %.3f", id ? ", " : "", rgb[0], rgb[1], rgb[2]);
    colours += colour;
  }
  // The legend lists the ids present (0..5 for 6 segments), not the 24 annotated: ParaView finds the values
  // shown (its "active" annotations) when it colours by SegmentId and, with AutomaticRescaleRangeMode 2 ("Update
  // on 'Apply'"), again on every Apply; ShowIndexedColorActiveValues draws only those, each in its colour.
  // LPS and ContextLPS are coloured by their first component, level 1 (fine detail, as the CLI's pictures), not
  // by the magnitude over every level, which is nearly uniform.
  return "{ \"array_lookup_tables\": { \"SegmentId\": { \"PVLookupTable\": { \"IndexedLookup\": 1, "
         "\"AnnotationsInitialized\": 1, \"AutomaticRescaleRangeMode\": 2, "
         "\"ShowIndexedColorActiveValues\": 1, "
         "\"Annotations\": [" +
    annotations + "], \"IndexedColors\": [" + colours +
    "] } }, "
    "\"LPS\": { \"PVLookupTable\": { \"VectorMode\": 1, \"VectorComponent\": 0 } }, "
    "\"ContextLPS\": { \"PVLookupTable\": { \"VectorMode\": 1, \"VectorComponent\": 0 } } } }";
}

struct PluginDefaults
{
  PluginDefaults()
  {
    vtkLaplacianPyramidThreading::UseEveryCoreByDefault(); // the project's one thread policy
    // Below the user's and the site's settings (priority 0 is the lowest), never saved into them.
    if (vtkSMSettings* settings = vtkSMSettings::GetInstance())
    {
      settings->AddCollectionFromString(segmentColourSettings(), 0.0);
    }
  }
};

const PluginDefaults Defaults;
} // namespace
