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

    <SourceProxy name="ContextSignature" class="vtkContextSignature" label="Context Signature">
      <Documentation
        long_help="Context 3DLPS: a point signature averaged over the edge-hop rings 0..NumberOfRings around each vertex."
        short_help="Ring-averaged (context) signature.">
        For each vertex v, ring i holds the vertices exactly i edge hops away (ring 0 = v); the output array
        Context&lt;name&gt; (e.g. ContextLPS) holds the mean signature of rings 0..nr, m (nr + 1) components,
        ring-major. An empty ring (small component) repeats the last non-empty mean. Works on LPS, HKS or WKS.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"/>
        <Documentation>A triangle mesh carrying a point signature (apply Laplacian Pyramid Signature first).</Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputArray" label="Signature" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point signature to average: LPS (the active scalars of the signature filters, so the default), HKS or WKS.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="NumberOfRings" command="SetNumberOfRings" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="0" max="50"/>
        <Documentation>nr, the outermost ring: the output has m (nr + 1) components.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Laplacian Pyramid"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="SignatureMatcher" class="vtkSignatureMatcher" label="Signature Matcher">
      <Documentation
        long_help="Point-correspondence candidates by the chi-square distance of context signatures, on the same or another mesh."
        short_help="Chi-square correspondence candidates.">
        Colours the target by the chi-square distance sum (h1 - h2)^2 / (h1 + h2) from the source point's
        signature (point array ChiSquareDistance) and outputs the best NumberOfCandidates points on port 1
        (arrays PointId, ChiSquareDistance, Rank, SourcePointId), merging candidates closer than
        MergeDistanceFactor x the target's mean edge length. Without a Source, the target is its own source and the
        source point is excluded unless IncludeSource is on. Pick the source points (Select Points On, then Copy
        Active Selection on the Selection input) or type their ids.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"/>
        <Documentation>The target mesh, with a context signature (apply Context Signature first).</Documentation>
      </InputProperty>
      <InputProperty name="Source" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Optional: the mesh the source point lies on. Leave empty to match within the target.</Documentation>
      </InputProperty>
      <InputProperty name="Selection" command="SetInputConnection" port_index="2">
        <DataTypeDomain name="input_type">
          <DataType value="vtkSelection"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
          <SelectionInput/>
        </Hints>
        <Documentation>Optional: picked source points (Select Points On, then Copy Active Selection); they replace
          Source Point Id(s). Ids refer to the source mesh (the target when there is no Source).</Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputArray" label="Signature" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point signature compared (default ContextLPS), on both meshes.</Documentation>
      </StringVectorProperty>
      <IdTypeVectorProperty name="SourcePointId" command="SetSourcePointId" number_of_elements="1" default_values="0">
        <Documentation>The source point's id (used when Source Point Ids is empty).</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="SourcePointIds" command="AddSourcePointId" clean_command="RemoveAllSourcePointIds"
                            repeat_command="1" number_of_elements_per_command="1" number_of_elements="0"
                            panel_visibility="advanced">
        <Documentation>Several source points at once (a landmark set); ChiSquareDistance gets one component each.</Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="NumberOfCandidates" command="SetNumberOfCandidates" number_of_elements="1" default_values="3">
        <IntRangeDomain name="range" min="1" max="100"/>
        <Documentation>k, the candidates kept per source point.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MergeDistanceFactor" command="SetMergeDistanceFactor" number_of_elements="1" default_values="10">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Candidates closer than this many mean edge lengths (Euclidean) to a better one are dropped.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="IncludeSource" command="SetIncludeSource" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Matching within one mesh: may the source point be its own candidate?</Documentation>
      </IntVectorProperty>
      <OutputPort name="Target" index="0"/>
      <OutputPort name="Candidates" index="1"/>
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
