/**
 * @class   vtkContextSignature
 * @brief   Context 3DLPS: a per-vertex signature averaged over the edge-hop rings 0..NumberOfRings around each vertex.
 *
 * ring_i(v) = the vertices exactly i edge hops from v (ring_0 = {v}); S̄_i = the mean of the input signature over
 * ring_i (an empty ring, on a small component, repeats the last non-empty mean). Output: the input mesh with all
 * its arrays plus the point array "Context<name>" (e.g. "ContextLPS"), m·(NumberOfRings+1) components, ring-major:
 * component i·m + k is ring i, level k + 1. The signature is chosen with SetInputArrayToProcess (default the point
 * array "LPS"); HKS and WKS work too. The algorithm lives in Filters/Core/ContextSignature.h.
 *
 * Distributed (the mesh partitioned over several processes of Controller): each process fetches the triangles
 * NumberOfRings − 1 rings beyond its own vertices and the signature of that halo once, then computes its own rows;
 * the result equals the serial run's up to summation order.
 */
#ifndef vtkContextSignature_h
#define vtkContextSignature_h

#include "vtkLaplacianPyramidFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class vtkMultiProcessController;

class VTKLAPLACIANPYRAMIDFILTERS_EXPORT vtkContextSignature : public vtkPolyDataAlgorithm
{
public:
  static vtkContextSignature* New();
  vtkTypeMacro(vtkContextSignature, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// nr, the outermost ring (≥ 0, default 10).
  vtkSetMacro(NumberOfRings, int);
  vtkGetMacro(NumberOfRings, int);

  ///@{
  /// The processes a partitioned mesh is spread over; default: the global controller (pvbatch's MPI controller).
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  ///@{
  /// Of the last distributed run on this process: the vertices it owns, and the halo copies it fetched.
  vtkGetMacro(OwnedVertices, vtkIdType);
  vtkGetMacro(HaloVertices, vtkIdType);
  ///@}
  ///@}

protected:
  vtkContextSignature();
  ~vtkContextSignature() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfRings = 10;
  vtkMultiProcessController* Controller = nullptr;
  vtkIdType OwnedVertices = 0;
  vtkIdType HaloVertices = 0;

private:
  vtkContextSignature(const vtkContextSignature&) = delete;
  void operator=(const vtkContextSignature&) = delete;
};

#endif
