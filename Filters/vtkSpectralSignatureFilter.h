/**
 * @class   vtkSpectralSignatureFilter
 * @brief   Base of the spectral baselines (vtkHeatKernelSignature, vtkWaveKernelSignature).
 *
 * Computes the NumberOfEigenpairs smallest eigenpairs of the cotangent Laplace–Beltrami operator with lumped mass
 * (Algorithms/LaplaceBeltrami.h) and hands them to the subclass's signature. Output: the input mesh with all
 * its arrays, plus the subclass's point array, its samples (times or energies) as field data, and the field data
 * "LaplacianEigenvalues". Polygons are fan-triangulated for the computation; lines and vertices are ignored.
 *
 * The eigenpairs are kept between runs and reused while the input's points and cells (their MTimes and sizes) and
 * NumberOfEigenpairs stay the same: changing only NumberOfSamples recomputes only the signature.
 */
#ifndef vtkSpectralSignatureFilter_h
#define vtkSpectralSignatureFilter_h

#include "vtkLaplacianPyramidFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <memory>
#include <string>
#include <vector>

namespace lps
{
struct Eigenpairs;
namespace adapters
{
struct TriangleMeshView;
}
}

class VTKLAPLACIANPYRAMIDFILTERS_EXPORT vtkSpectralSignatureFilter : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkSpectralSignatureFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// K, the number of smallest eigenpairs used (default 100; at least 2 and fewer than the vertex count).
  static constexpr int DefaultNumberOfEigenpairs = 100;
  vtkSetMacro(NumberOfEigenpairs, int);
  vtkGetMacro(NumberOfEigenpairs, int);
  ///@}

  ///@{
  /// Number of samples (times for HKS, energies for WKS): the output array's components (default 100).
  static constexpr int DefaultNumberOfSamples = 100;
  vtkSetMacro(NumberOfSamples, int);
  vtkGetMacro(NumberOfSamples, int);
  ///@}

  ///@{
  /// The last run: did it reuse the eigenpairs of an earlier run, and how long did computing them take (0 when
  /// reused; seconds)?
  vtkGetMacro(ReusedEigenpairs, bool);
  vtkGetMacro(EigenpairSeconds, double);
  ///@}

  /// Frees the kept eigenpairs; the next run recomputes them.
  void ReleaseEigenpairCache();

protected:
  vtkSpectralSignatureFilter();
  ~vtkSpectralSignatureFilter() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// The signature (n × NumberOfSamples, row-major) and its sample values; throws std::exception on failure.
  virtual std::vector<double> ComputeSignature(const lps::Eigenpairs& pairs, std::vector<double>& samples) = 0;
  virtual const char* GetSignatureName() const = 0; ///< point array name, e.g. "HKS"
  virtual const char* GetSampleName() const = 0;    ///< field data name of the samples, e.g. "HKSTimes"

  int NumberOfEigenpairs = DefaultNumberOfEigenpairs;
  int NumberOfSamples = DefaultNumberOfSamples;
  bool ReusedEigenpairs = false;
  double EigenpairSeconds = 0.0;

private:
  struct EigenpairCache;
  std::unique_ptr<EigenpairCache> Cache;

  /// The K smallest eigenpairs of mesh in Cache, computed unless the cached ones are of this geometry and K.
  /// Throws lps::Cancelled when aborted, std::exception on failure.
  void RequireEigenpairs(vtkPolyData* input, const lps::adapters::TriangleMeshView& mesh);

  vtkSpectralSignatureFilter(const vtkSpectralSignatureFilter&) = delete;
  void operator=(const vtkSpectralSignatureFilter&) = delete;
};

#endif
