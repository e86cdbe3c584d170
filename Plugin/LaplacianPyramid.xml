<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="LaplacianPyramidSignature" class="vtkLaplacianPyramidSignature"
                 label="Laplacian Pyramid Signature">
      <Documentation
        long_help="Per-vertex 3D Laplacian Pyramid Signature of a triangle mesh: point array LPS with one component per level."
        short_help="3D Laplacian Pyramid Signature.">
        For each level k = 1..m: C = G·C (Gaussian smoothing over a Euclidean 3σ ball, G built once on the input),
        δ_k = C − Σ w_ij C_j / Σ w_ij with cotangent weights w_ij = cot α_ij + cot β_ij on the current C,
        S_k = |δ_k|, then C = C − δ_k. Output: the input mesh with its arrays, plus the point array LPS
        (m components S1..Sm), optionally LPSDelta (3m components), and field data LPSSigma and LPSScale.
        Quads and polygons are split into triangles for the computation; lines and vertices are ignored.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A triangle (or polygon) surface mesh. Apply Extract Surface first to other data sets.</Documentation>
      </InputProperty>
      <IntVectorProperty name="NumberOfLevels" command="SetNumberOfLevels" number_of_elements="1" default_values="30">
        <IntRangeDomain name="range" min="1" max="200"/>
        <Documentation>Number of pyramid levels m: the LPS array gets m components S1..Sm.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SigmaFactor" command="SetSigmaFactor" number_of_elements="1" default_values="1.0">
        <DoubleRangeDomain name="range" min="0.01" max="10"/>
        <Documentation>σ of the Gaussian = SigmaFactor × the mean edge length of the input. Larger values smooth
          more per level and make the operator denser (cost grows with SigmaFactor³).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Sigma" command="SetSigma" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Absolute σ in the mesh's units. 0 (default) uses SigmaFactor; a value > 0 overrides it.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ScaleNormalization" command="SetScaleNormalization" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="None"/>
          <Entry value="1" text="Mean Edge Length"/>
          <Entry value="2" text="Sqrt Area"/>
        </EnumerationDomain>
        <Documentation>Divide the signature by the input's mean edge length or by the square root of its surface
          area, so that signatures of differently sized shapes compare. None keeps the mesh's units.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GaussianWeights" command="SetGaussianWeights" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Fixed"/>
          <Entry value="1" text="Updated"/>
        </EnumerationDomain>
        <Documentation>Fixed (default): G is built once on the input positions. Updated: G is rebuilt on the
          smoothed positions at every level (the literal reading of the paper); this is blurring mean shift and
          collapses vertices into clusters (on the Princeton cup, model 21, the median |δ| drops to about 1e-11).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LaplacianWeights" command="SetLaplacianWeights" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Updated"/>
          <Entry value="1" text="Fixed"/>
        </EnumerationDomain>
        <Documentation>Updated (default): cotangent weights on the current positions of each level. Fixed: the
          weights are computed once, on the input positions.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OutputDeltaCoordinates" command="SetOutputDeltaCoordinates" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Also output the highpass vectors δ_k as the point array LPSDelta (3 components per level).</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Pyramid">
        <Property name="NumberOfLevels"/>
        <Property name="SigmaFactor"/>
        <Property name="Sigma"/>
        <Property name="ScaleNormalization"/>
      </PropertyGroup>
      <PropertyGroup label="Reading of the paper">
        <Property name="GaussianWeights"/>
        <Property name="LaplacianWeights"/>
      </PropertyGroup>
      <PropertyGroup label="Output">
        <Property name="OutputDeltaCoordinates"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Laplacian Pyramid"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="HeatKernelSignature" class="vtkHeatKernelSignature" label="Heat Kernel Signature">
      <Documentation
        long_help="Heat kernel signature: point array HKS with one component per time, from the smallest eigenpairs of the cotangent Laplace-Beltrami operator."
        short_help="Heat kernel signature (HKS).">
        A spectral baseline for the Laplacian Pyramid Signature: computes the NumberOfEigenpairs smallest eigenpairs of
        L phi = lambda M phi (cotangent stiffness L, lumped mass M) by shift-invert Lanczos, then the HKS at
        NumberOfSamples times. Times are log-spaced over [4 ln10 / lambda_max, 4 ln10 / lambda_1]; each time is scaled by the sum of exp(-t lambda_k). Field data: HKS sample values and LaplacianEigenvalues.
        Much slower than the pyramid on large meshes (an eigendecomposition).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A triangle surface mesh without isolated vertices.</Documentation>
      </InputProperty>
      <IntVectorProperty name="NumberOfEigenpairs" command="SetNumberOfEigenpairs" number_of_elements="1" default_values="100">
        <IntRangeDomain name="range" min="2" max="500"/>
        <Documentation>K, the number of smallest eigenpairs (fewer than the number of vertices). The cost grows with K.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfSamples" command="SetNumberOfSamples" number_of_elements="1" default_values="100">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>Number of times: the components of the HKS array.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Laplacian Pyramid"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="WaveKernelSignature" class="vtkWaveKernelSignature" label="Wave Kernel Signature">
      <Documentation
        long_help="Wave kernel signature: point array WKS with one component per energie, from the smallest eigenpairs of the cotangent Laplace-Beltrami operator."
        short_help="Wave kernel signature (WKS).">
        A spectral baseline for the Laplacian Pyramid Signature: computes the NumberOfEigenpairs smallest eigenpairs of
        L phi = lambda M phi (cotangent stiffness L, lumped mass M) by shift-invert Lanczos, then the WKS at
        NumberOfSamples energies. Log-energies evenly spaced over [log lambda_1 + 2s, log lambda_max - 2s], s = 7 (log lambda_max - log lambda_1) / 100, normalised per energy. Field data: WKS sample values and LaplacianEigenvalues.
        Much slower than the pyramid on large meshes (an eigendecomposition).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A triangle surface mesh without isolated vertices.</Documentation>
      </InputProperty>
      <IntVectorProperty name="NumberOfEigenpairs" command="SetNumberOfEigenpairs" number_of_elements="1" default_values="100">
        <IntRangeDomain name="range" min="2" max="500"/>
        <Documentation>K, the number of smallest eigenpairs (fewer than the number of vertices). The cost grows with K.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfSamples" command="SetNumberOfSamples" number_of_elements="1" default_values="100">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>Number of energies: the components of the WKS array.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Laplacian Pyramid"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="sources">
    <SourceProxy name="OFFMeshReader" class="vtkOFFMeshReader" label="OFF Mesh Reader">
      <Documentation
        long_help="Reads Object File Format (.off) triangle and polygon meshes."
        short_help="Reads .off meshes.">
        Reads OFF, COFF and NOFF files (Princeton Segmentation Benchmark, TOSCA, CGAL data). Vertex and face colours
        become the Colors arrays. Malformed files are reported with the offending line.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The .off file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="off" file_description="Object File Format mesh"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
