#include "lpsSteps.h"

#include "lpsMeshIO.h"
#include "lpsOutputPaths.h"
#include "lpsVTKMeshConversion.h"

#include "vtkContextSignature.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace lps
{
namespace cli
{

std::string fileSize(const std::string& path)
{
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
  {
    return "";
  }
  const double bytes = static_cast<double>(std::filesystem::file_size(path, ec));
  if (ec)
  {
    return "";
  }
  std::ostringstream text;
  text << std::fixed << std::setprecision(1);
  if (bytes < 1e3)
  {
    text << std::setprecision(0) << bytes << " bytes";
  }
  else if (bytes < 1e6)
  {
    text << bytes / 1e3 << " kB";
  }
  else if (bytes < 1e9)
  {
    text << bytes / 1e6 << " MB";
  }
  else
  {
    text << bytes / 1e9 << " GB";
  }
  return text.str();
}

void reportWritten(const std::string& path, const std::string& what)
{
  if (progressShown())
  {
    const std::string size = fileSize(path);
    const std::string details = size.empty() ? what : what.empty() ? size : size + "; " + what;
    std::cerr << "lps: wrote " << path << (details.empty() ? "" : " (" + details + ")") << "\n";
  }
}

namespace
{
/// "point arrays LPS (30 levels), Density": the arrays of one kind of attribute, with their sizes.
std::string arraysOf(vtkDataSetAttributes* attributes, const char* where)
{
  std::string names;
  int count = 0;
  for (int i = 0; i < attributes->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* array = attributes->GetAbstractArray(i);
    if (!array || !array->GetName())
    {
      continue;
    }
    const std::string name = array->GetName();
    names += (names.empty() ? "" : ", ") + name;
    const int components = array->GetNumberOfComponents();
    const bool single = vtkDataArray::SafeDownCast(array) && array->GetDataType() == VTK_DOUBLE &&
      singlePrecisionOutput() && writtenInSinglePrecision(name.c_str());
    if (components > 1 || single)
    {
      names += " (";
      if (components > 1)
      {
        names += std::to_string(components) + (name == "LPS" ? " levels" : " components");
      }
      names += single ? std::string(components > 1 ? ", " : "") + "single precision" : "";
      names += ")";
    }
    ++count;
  }
  return count == 0 ? "" : std::string(where) + (count > 1 ? " arrays " : " array ") + names;
}
} // namespace

std::string meshContents(vtkPolyData* mesh, const std::string& path)
{
  std::string text =
    std::to_string(mesh->GetNumberOfPoints()) + " points, " + std::to_string(mesh->GetNumberOfPolys()) + " polygons";
  // Cell data first: SegmentId is on the faces (and copied to the points).
  std::string kept = arraysOf(mesh->GetCellData(), "cell");
  const std::string points = arraysOf(mesh->GetPointData(), "point");
  kept += (kept.empty() || points.empty() ? "" : "; ") + points;
  if (!kept.empty())
  {
    text += keepsArrays(path) ? "; " + kept : "; geometry only: " + lowerExtension(path) + " keeps no arrays";
  }
  return text;
}

bool hasRobustSignature(vtkPolyData* mesh)
{
  return mesh->GetPointData()->GetArray("LPS") &&
    lps::adapters::fieldRecord(mesh->GetFieldData(), "LPSRobust").value_or(0.0) != 0.0;
}

namespace
{
/// The option that asks for another signature than the mesh's LPS ("" when none does, or it has none): a pyramid
/// option, or --robust / --paper asking for the other mode. Without them the input's own LPS serves.
std::string optionAskingAgain(vtkPolyData* mesh, const Arguments& args)
{
  if (!mesh->GetPointData()->GetArray("LPS"))
  {
    return "";
  }
  for (const char* option : PaperPyramidOptions)
  {
    if (args.get(option))
    {
      return option;
    }
  }
  if ((args.flag("--robust") || args.flag("--paper")) && robustAsked(args) != hasRobustSignature(mesh))
  {
    return args.flag("--robust") ? "--robust" : "--paper";
  }
  if (args.get("--hole-caps"))
  {
    return "--hole-caps";
  }
  return "";
}
} // namespace

bool robustSignatureFor(vtkPolyData* mesh, const Arguments& args)
{
  return mesh->GetPointData()->GetArray("LPS") && optionAskingAgain(mesh, args).empty() ? hasRobustSignature(mesh)
                                                                                        : robustAsked(args);
}

vtkSmartPointer<vtkPolyData> withSignature(
  vtkPolyData* mesh, const Arguments& args, const std::string& name, int levels)
{
  vtkSmartPointer<vtkPolyData> input = mesh;
  if (mesh->GetPointData()->GetArray("LPS"))
  {
    // The input's LPS serves unless an option asks for another signature: then it is computed again, said.
    const std::string asked = optionAskingAgain(mesh, args);
    if (asked.empty())
    {
      return mesh;
    }
    if (progressShown())
    {
      std::cerr << "lps: note: '" << name << "' has an LPS array; it is computed again, as " << asked << " asks\n";
    }
    input = vtkSmartPointer<vtkPolyData>::New();
    input->ShallowCopy(mesh);
    for (const char* derived : { "LPS", "LPSDelta", "ContextLPS" })
    {
      input->GetPointData()->RemoveArray(derived);
    }
    // The context's records go with it (the signature filter replaces the LPS ones itself).
    lps::adapters::removeFieldRecords(input->GetFieldData(), "Context");
  }
  vtkSmartPointer<vtkLaplacianPyramidSignature> signature = signatureFilter(args);
  if (levels > 0 && !args.get("--levels") && !signature->GetRobust())
  {
    signature->SetNumberOfLevels(levels); // the paper's pyramid only: the robust scales are fixed
  }
  signature->SetInputData(input);
  if (!updateToNonEmptyOutput(signature, std::string("the signature of '") + name + "'"))
  {
    return nullptr;
  }
  return signature->GetOutput();
}

vtkSmartPointer<vtkPolyData> withContext(
  vtkPolyData* mesh, const Arguments& args, const std::string& name, StageTimer* timer)
{
  vtkSmartPointer<vtkPolyData> current = withSignature(mesh, args, name);
  if (!current)
  {
    return nullptr;
  }
  if (timer)
  {
    timer->stage("signature");
  }
  if (mesh->GetPointData()->GetArray("ContextLPS") && current == mesh && !args.get("--rings"))
  {
    return current; // already there, and no other ring count asked for
  }
  auto context = vtkSmartPointer<vtkContextSignature>::New();
  // The context follows the signature's mode: a robust LPS (computed, or read from the input) gets the robust
  // context, whose array holds what the matcher compares for it. --rings counts its scales either way: hop rings
  // for the paper's, heat-average scales for the robust one.
  context->SetRobust(hasRobustSignature(current));
  if (context->GetRobust())
  {
    context->SetRobustNumberOfScales(args.integer("--rings", vtkContextSignature::DefaultRobustNumberOfScales));
  }
  else
  {
    context->SetNumberOfRings(args.integer("--rings", vtkContextSignature::DefaultNumberOfRings));
  }
  if (args.get("--hole-caps"))
  {
    context->SetRobustHoleCapPerimeter(args.number("--hole-caps", 0.0)); // checked with the signature's options
  }
  context->SetInputData(current);
  if (!updateToNonEmptyOutput(context, std::string("the context signature of '") + name + "'"))
  {
    return nullptr;
  }
  if (timer)
  {
    timer->stage("context");
  }
  return context->GetOutput();
}

vtkSmartPointer<vtkLabelSwopSegmentation> segmentationFilter(const Arguments& args)
{
  auto segmentation = vtkSmartPointer<vtkLabelSwopSegmentation>::New();
  segmentation->SetNumberOfSegments(args.integer("-n", 2));
  segmentation->SetLevel(args.integer("--level", vtkLabelSwopSegmentation::DefaultLevel));
  segmentation->SetRobustLevel(args.integer("--robust-level", vtkLabelSwopSegmentation::DefaultRobustLevel));
  segmentation->SetNumberOfRings(args.integer("--rings", vtkLabelSwopSegmentation::DefaultNumberOfRings));
  segmentation->SetSigma(args.number("--density-sigma", 0.0));
  segmentation->SetExemplarMode(args.choice("--exemplars",
    { { "minima", vtkLabelSwopSegmentation::EXEMPLARS_AT_MINIMA },
      { "maxima", vtkLabelSwopSegmentation::EXEMPLARS_AT_MAXIMA } },
    vtkLabelSwopSegmentation::EXEMPLARS_AT_MINIMA));
  segmentation->SetMergeCriterion(args.choice("--merge",
    { { "ward", vtkLabelSwopSegmentation::MERGE_BY_SIGNATURE_WARD },
      { "boundary", vtkLabelSwopSegmentation::MERGE_BY_BOUNDARY_DENSITY } },
    vtkLabelSwopSegmentation::MERGE_BY_SIGNATURE_WARD));
  segmentation->SetCreaseWeight(args.number("--crease-weight", vtkLabelSwopSegmentation::DefaultCreaseWeight));
  segmentation->SetCreaseFactor(args.number("--crease-factor", vtkLabelSwopSegmentation::DefaultCreaseFactor));
  segmentation->SetShortCutExponent(args.number("--short-cut", vtkLabelSwopSegmentation::DefaultShortCutExponent));
  segmentation->SetMaximumLimbs(args.integer("--limbs", vtkLabelSwopSegmentation::DefaultMaximumLimbs));
  segmentation->SetBoundaryReach(args.number("--boundary-reach", vtkLabelSwopSegmentation::DefaultBoundaryReach));
  segmentation->SetBoundarySmoothness(
    args.number("--boundary-smoothness", vtkLabelSwopSegmentation::DefaultBoundarySmoothness));
  segmentation->SetConnectSegments(args.choice("--islands", { { "absorb", 1 }, { "keep", 0 } }, 1));
  // The ranges here, before any work; the filter checks them again for its other users.
  const auto positive = [&](const char* name, double value, bool zeroAllowed, const char* range) {
    if (!(zeroAllowed ? value >= 0.0 : value > 0.0) || !std::isfinite(value))
    {
      throw UsageError(std::string(name) + " expects " + range + ", got " + args.get(name).value_or(""));
    }
  };
  if (segmentation->GetNumberOfSegments() < 1)
  {
    throw UsageError("-n expects at least 1 segment, got " + std::to_string(segmentation->GetNumberOfSegments()));
  }
  if (segmentation->GetLevel() < 1)
  {
    throw UsageError("--level expects a signature level >= 1, got " + std::to_string(segmentation->GetLevel()));
  }
  if (segmentation->GetRobustLevel() < 1 || segmentation->GetRobustLevel() > 16)
  {
    throw UsageError(
      "--robust-level expects a robust level 1..16, got " + std::to_string(segmentation->GetRobustLevel()));
  }
  if (segmentation->GetNumberOfRings() < 0)
  {
    throw UsageError("--rings expects >= 0, got " + std::to_string(segmentation->GetNumberOfRings()));
  }
  if (segmentation->GetMaximumLimbs() < 0 || segmentation->GetMaximumLimbs() > 63)
  {
    throw UsageError("--limbs expects 0..63 (0 = off), got " + std::to_string(segmentation->GetMaximumLimbs()));
  }
  positive("--density-sigma", segmentation->GetSigma(), true, ">= 0 (0: the signature's sigma)");
  positive("--crease-weight", segmentation->GetCreaseWeight(), true, ">= 0");
  positive("--crease-factor", segmentation->GetCreaseFactor(), true, ">= 0 (0: off)");
  positive("--short-cut", segmentation->GetShortCutExponent(), true, ">= 0 (0: off)");
  positive("--boundary-smoothness", segmentation->GetBoundarySmoothness(), false, "> 0");
  const double reach = segmentation->GetBoundaryReach();
  if (!(reach >= 0.0 && reach <= 1.0))
  {
    throw UsageError("--boundary-reach expects 0..1 (0 = off), got " + args.get("--boundary-reach").value_or(""));
  }
  return segmentation;
}

bool writeSegmentFile(vtkPolyData* segmented, const std::string& path)
{
  vtkDataArray* faceLabels = segmented->GetCellData()->GetArray("SegmentId");
  std::ofstream out(path);
  // Polygons only (vtkPolyData orders its cells verts, lines, polys, strips), in the file's order.
  const vtkIdType first = segmented->GetNumberOfVerts() + segmented->GetNumberOfLines();
  for (vtkIdType f = first; faceLabels && f < first + segmented->GetNumberOfPolys(); ++f)
  {
    out << static_cast<long long>(faceLabels->GetTuple1(f)) << "\n";
  }
  if (segmented->GetNumberOfStrips() > 0)
  {
    std::cerr << "lps: warning: the .seg file lists the polygons only, not the " << segmented->GetNumberOfStrips()
              << " triangle strips\n";
  }
  out.close();
  if (!faceLabels || !out)
  {
    std::cerr << "lps: error: cannot write '" << path << "'" << (faceLabels ? "" : ": the mesh has no SegmentId")
              << "\n";
    return false;
  }
  return true;
}

} // namespace cli
} // namespace lps
