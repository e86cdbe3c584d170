<ServerManagerConfiguration>
  <ProxyGroup name="lps_internal_filters">
    <!-- Not in any menu: the properties HeatKernelSignature and WaveKernelSignature inherit. -->
    <SourceProxy name="SpectralSignatureBase" class="vtkHeatKernelSignature" label="Spectral Signature">
      <Documentation
        long_help="The common properties of the heat and wave kernel signatures."
        short_help="Spectral signature properties.">
        The input and NumberOfEigenpairs, shared by HeatKernelSignature and WaveKernelSignature; each adds its own
        NumberOfSamples (ParaView does not let a derived proxy redefine a property of its base).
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
    </SourceProxy>
  </ProxyGroup>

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
        On a pvserver or pvbatch under mpiexec, after D3 and Extract Surface, it runs distributed: each rank
        computes its own vertices and exchanges only a 3σ halo per level, with the serial run's values.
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
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Robust" value="0"/>
        </Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="SigmaFactor" command="SetSigmaFactor" number_of_elements="1" default_values="1.0">
        <DoubleRangeDomain name="range" min="0.01" max="10"/>
        <Documentation>σ of the Gaussian = SigmaFactor × the mean edge length of the input. Larger values smooth
          more per level and make the operator denser (cost grows with SigmaFactor³). Before it builds the Gaussian, the filter warns when the estimate says it would need over half of the machine's memory, or the levels over a minute.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Robust" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Sigma" command="SetSigma" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Absolute σ in the mesh's units. 0 (default) uses SigmaFactor; a value > 0 overrides it.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Robust" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="ScaleNormalization" command="SetScaleNormalization" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="None"/>
          <Entry value="1" text="Mean Edge Length"/>
          <Entry value="2" text="Sqrt Area"/>
        </EnumerationDomain>
        <Documentation>Divide the signature by the input's mean edge length or by the square root of its surface
          area, so that signatures of differently sized shapes compare. None keeps the mesh's units.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Robust" value="0"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="GaussianWeights" command="SetGaussianWeights" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Fixed"/>
          <Entry value="1" text="Updated"/>
        </EnumerationDomain>
        <Documentation>Fixed (default): G is built once on the input positions. Updated: G is rebuilt on the
          smoothed positions at every level (the literal reading of the paper); this is blurring mean shift and
          collapses vertices into clusters (on the Princeton cup, model 21, the median |δ| drops to about 1e-11).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Robust" value="0"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="LaplacianWeights" command="SetLaplacianWeights" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Updated"/>
          <Entry value="1" text="Fixed"/>
        </EnumerationDomain>
        <Documentation>Updated (default): cotangent weights on the current positions of each level. Fixed: the
          weights are computed once, on the input positions.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Robust" value="0"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="OutputDeltaCoordinates" command="SetOutputDeltaCoordinates" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Also output the highpass vectors δ_k as the point array LPSDelta (3 components per level).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Robust" command="SetRobust" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Resolution-robust signature (default on; off: the paper's signature, whose pyramid the properties it shows set): RobustNumberOfLevels implicit heat steps C_k = (M + tL)^-1 M C_k-1 with t = RobustDiffusionFactor × surface area (cotangent stiffness L, lumped mass M, one sparse factorisation, no eigendecomposition); LPS then holds 2 values per level, the part of (C_k-1 − C_k)·normal / √area above and below 0. The same shape gives nearly the same values at any triangulation and resolution, and it wins every measured use (Documentation/robustness.md). The pyramid and paper-reading properties do not apply. A mesh spread over several processes is gathered onto the first, computed there, and each gets its rows back.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RobustNumberOfLevels" command="SetRobustNumberOfLevels" number_of_elements="1" default_values="16" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100"/>
        <Documentation>Robust mode: the number of heat steps m (≥ 1, default 16); LPS gets 2m components.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Robust" value="1"/>
        </Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="RobustDiffusionFactor" command="SetRobustDiffusionFactor" number_of_elements="1" default_values="1e-4" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-7" max="1e-2"/>
        <Documentation>Robust mode: the time of one heat step as a fraction of the surface area (> 0, default 1e-4, chosen by leave-one-class-out cross-validation on TOSCA over shared, re-meshed, cross-resolution and perturbed pairs).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Robust" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RobustHoleCapPerimeter" command="SetRobustHoleCapPerimeter" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>Robust mode: boundary loops up to this length, as a fraction of √area, are capped (one centre vertex fanned to the rim) before the heat steps (≥ 0, default 1; 0: none), so that a hole changes the signature only where surface is missing; LPS keeps the input's points. Longer boundaries (a disc's rim is 3.5 √area) stay open. Field data LPSHoleCaps: the number of caps and this length.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Robust" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <PropertyGroup label="Robust mode">
        <Property name="Robust"/>
        <Property name="RobustNumberOfLevels"/>
        <Property name="RobustDiffusionFactor"/>
        <Property name="RobustHoleCapPerimeter"/>
      </PropertyGroup>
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

    <!-- HKS and WKS share their input and NumberOfEigenpairs: SpectralSignatureBase (group
         lps_internal_filters, at the top of this file: ParaView needs a base defined before its use) holds them;
         each proxy adds its documentation, NumberOfSamples, the panel group and the menu entry (a derived proxy gets
         the base's hints without their attributes). -->
    <SourceProxy name="HeatKernelSignature" class="vtkHeatKernelSignature" label="Heat Kernel Signature"
      base_proxygroup="lps_internal_filters" base_proxyname="SpectralSignatureBase">
      <Documentation
        long_help="Heat kernel signature: point array HKS with one component per time, from the smallest eigenpairs of the cotangent Laplace-Beltrami operator."
        short_help="Heat kernel signature (HKS).">
        A spectral baseline for the Laplacian Pyramid Signature: computes the NumberOfEigenpairs smallest eigenpairs of
        L phi = lambda M phi (cotangent stiffness L, lumped mass M) by shift-invert Lanczos, then the HKS at
        NumberOfSamples times. Times are log-spaced over [4 ln10 / lambda_max, 4 ln10 / lambda_1]; each time is scaled by the sum of exp(-t lambda_k). Field data: HKS sample values and LaplacianEigenvalues.
        Much slower than the pyramid on large meshes (an eigendecomposition).
      </Documentation>
      <IntVectorProperty name="NumberOfSamples" command="SetNumberOfSamples" number_of_elements="1" default_values="100">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>Number of times: the components of the HKS array.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Spectrum">
        <Property name="NumberOfEigenpairs"/>
        <Property name="NumberOfSamples"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Laplacian Pyramid"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="WaveKernelSignature" class="vtkWaveKernelSignature" label="Wave Kernel Signature"
      base_proxygroup="lps_internal_filters" base_proxyname="SpectralSignatureBase">
      <Documentation
        long_help="Wave kernel signature: point array WKS with one component per energy, from the smallest eigenpairs of the cotangent Laplace-Beltrami operator."
        short_help="Wave kernel signature (WKS).">
        A spectral baseline for the Laplacian Pyramid Signature: computes the NumberOfEigenpairs smallest eigenpairs of
        L phi = lambda M phi (cotangent stiffness L, lumped mass M) by shift-invert Lanczos, then the WKS at
        NumberOfSamples energies. Log-energies evenly spaced over [log lambda_1 + 2s, log lambda_max - 2s], s = 7 (log lambda_max - log lambda_1) / 100, normalised per energy. Field data: WKS sample values and LaplacianEigenvalues.
        Much slower than the pyramid on large meshes (an eigendecomposition).
      </Documentation>
      <IntVectorProperty name="NumberOfSamples" command="SetNumberOfSamples" number_of_elements="1" default_values="100">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>Number of energies: the components of the WKS array.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Spectrum">
        <Property name="NumberOfEigenpairs"/>
        <Property name="NumberOfSamples"/>
      </PropertyGroup>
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
        Runs distributed on a D3-partitioned mesh (each rank fetches the rings around its own vertices).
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
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Robust" value="0"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="Robust" command="SetRobust" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Heat averages in surface units (default on; off: the paper's hop rings, NumberOfRings): D_0 = the signature, D_j = max(0, (M + sL)^-1 M D_j-1) for j = 1..RobustNumberOfScales, s = RobustDiffusionFactor × surface area; D_j averages over a disc of radius about √(4js), weighted by area, whatever the sampling; scale j ≥ 2 is the band between two discs (RobustBands). Output m (nr + 1) components, scale-major. Pair it with the robust Laplacian Pyramid Signature (a signature of the other mode is refused). NumberOfRings does not apply. A mesh spread over several processes is gathered onto the first, computed there, and each gets its rows back.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RobustNumberOfScales" command="SetRobustNumberOfScales" number_of_elements="1" default_values="10" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="50"/>
        <Documentation>Robust mode: the number of averaging scales nr (≥ 0, default 10, chosen by leave-one-class-out cross-validation on TOSCA); the output has m (nr + 1) components.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Robust" value="1"/>
        </Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="RobustDiffusionFactor" command="SetRobustDiffusionFactor" number_of_elements="1" default_values="4e-3" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-7" max="1e-1"/>
        <Documentation>Robust mode: the time of one averaging step as a fraction of the surface area (> 0, default 4e-3, chosen by leave-one-class-out cross-validation on TOSCA).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Robust" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="RobustBands" command="SetRobustBands" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Robust mode: scale j ≥ 2 holds the band between the discs j − 1 and j, max(0, j D_j − (j−1) D_j-1), as the default mode's hop rings are rings (default on; chosen by leave-one-class-out cross-validation on TOSCA); off: the discs D_j.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Robust" value="1"/>
        </Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="RobustCoarseSpacing" command="SetRobustCoarseSpacing" number_of_elements="1" default_values="0.015" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.2"/>
        <Documentation>Robust mode: the averaging steps on a coarse space of aggregates this far apart along edges, as a fraction of √area (default 0.015): within 1–3% of the exact averages on TOSCA at a fraction of the cost; 0: the exact steps on every vertex (slower: one more sparse factorisation and 10 m solves).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Robust" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="RobustHandedness" command="SetRobustHandedness" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Robust mode: two more values per scale that a reflection swaps (default on): the handedness χ = n·(∇f × ∇g) of the signature's bulges and hollows, each averaged, split into max(χ, 0) and max(−χ, 0). Without it a point and its mirror twin on a symmetric shape (a left and a right leg) look alike. Output (m + 2)(nr + 1) components.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Robust" value="1"/>
        </Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="RobustHandednessWeight" command="SetRobustHandednessWeight" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Robust mode: the handedness values' area-weighted mean as a multiple of the signature's (default 1).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Robust" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RobustHoleCapPerimeter" command="SetRobustHoleCapPerimeter" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>Robust mode: boundary loops up to this length, as a fraction of √area, are capped before the averages (≥ 0, default 1; 0: none), a cap's centre holding the mean of its rim's values; the output keeps the input's points. Set it as on the robust signature upstream, whose operators are then reused.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Robust" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <PropertyGroup label="Context">
        <Property name="SelectInputArray"/>
        <Property name="NumberOfRings"/>
      </PropertyGroup>
      <PropertyGroup label="Robust mode">
        <Property name="Robust"/>
        <Property name="RobustNumberOfScales"/>
        <Property name="RobustDiffusionFactor"/>
        <Property name="RobustBands"/>
        <Property name="RobustCoarseSpacing"/>
        <Property name="RobustHoleCapPerimeter"/>
        <Property name="RobustHandedness"/>
        <Property name="RobustHandednessWeight"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Laplacian Pyramid"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="LabelSwopSegmentation" class="vtkLabelSwopSegmentation" label="Label Swop Segmentation">
      <Documentation
        long_help="Segments a mesh into NumberOfSegments parts from one level of its Laplacian Pyramid Signature (the paper's label-swop algorithm)."
        short_help="Signature-based mesh segmentation.">
        M = the signature's level h; N(v) = the largest |M(v) - M(u)| over the NumberOfRings-ring around v (local
        variation); D(v) = the Gaussian-weighted sum of N over that ring (density). Every vertex climbs through its
        1-ring to a local extremum of D (its exemplar); adjacent segments then merge until NumberOfSegments remain.
        Output: the point and cell arrays SegmentId (0 = the largest segment; a cell takes the majority label of its
        points), the point arrays LocalVariation and Density, and field data SegmentationSigma. The defaults
        (exemplars at minima of D, Ward merge of the mean signature) were chosen by measurement on the Princeton
        Segmentation Benchmark; the paper's literal reading is Exemplars = Maxima with Merge = Boundary Density.
        Runs distributed on a D3-partitioned mesh: each rank climbs on its own vertices, one rank merges the small
        segment graph.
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
        <Documentation>A triangle mesh with a point signature (apply Laplacian Pyramid Signature first).</Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputArray" label="Signature" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2" panel_visibility="advanced">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The multi-level point signature whose level M is taken (default LPS).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="NumberOfSegments" command="SetNumberOfSegments" number_of_elements="1" default_values="4">
        <IntRangeDomain name="range" min="1" max="50"/>
        <Documentation>n, the segments wanted. A mesh with more connected parts than n keeps one segment per part (with a warning).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Level" command="SetLevel" number_of_elements="1" default_values="7" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="30"/>
        <Documentation>With the paper's signature (Robust off upstream): h, the signature level used, 1-based like the paper's delta index (default 7, chosen by cross-validation; the signature must have at least h levels). Not used on the robust signature, the default, whose level is RobustLevel.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RobustLevel" command="SetRobustLevel" number_of_elements="1" default_values="4">
        <IntRangeDomain name="range" min="1" max="16"/>
        <Documentation>With the robust signature (the signature filter's default; field data LPSRobust): the robust level k whose magnitude S_k+ + S_k- is segmented (Level is then not used). Default 4, chosen by cross-validation on the Princeton benchmark.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfRings" command="SetNumberOfRings" number_of_elements="1" default_values="3">
        <IntRangeDomain name="range" min="0" max="20"/>
        <Documentation>nr, the ring radius (edge hops) of the local-variation and density neighbourhoods.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Sigma" command="SetSigma" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Sigma of the density kernel, in mesh units. 0 (default): the signature's sigma (field data LPSSigma), else the mean edge length.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ExemplarMode" command="SetExemplarMode" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Maxima"/>
          <Entry value="1" text="Minima"/>
        </EnumerationDomain>
        <Documentation>Minima (default): exemplars at local minima of D, i.e. part interiors. Maxima: at local maxima of D, the paper's literal reading (high D marks boundaries, so its segments grow around them).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MergeCriterion" command="SetMergeCriterion" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Signature Ward"/>
          <Entry value="1" text="Boundary Density"/>
        </EnumerationDomain>
        <Documentation>Signature Ward (default): join the adjacent pair whose union least increases the spread of M (Ward's criterion on vertex counts). Boundary Density: the paper's rule, join the pair whose weakest common-boundary vertex has the largest D (mirrored in Minima mode).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CreaseWeight" command="SetCreaseWeight" number_of_elements="1" default_values="6" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>c, at least 0: the Ward cost of a merge grows by c times the mean concave dihedral angle (radians) of the common boundary, so that parts meeting at concave creases merge last. Default 6, chosen by cross-validation with the short-cut exponent; 0: the plain Ward cost. Ignored by Boundary Density.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CreaseFactor" command="SetCreaseFactor" number_of_elements="1" default_values="0.1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>w, at least 0 (default 0.1, chosen by cross-validation): the Ward cost of a merge, with the crease and short-cut terms, is multiplied by (1 + w times the common boundary's mean concave dihedral angle over the mean of all boundaries between segments) / (1 + w), so that a boundary along a crease costs more in proportion however much the signatures differ: a box on a cylinder comes off at their crease rather than a disc on a flat face. 0: no factor. Ignored by Boundary Density.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ShortCutExponent" command="SetShortCutExponent" number_of_elements="1" default_values="2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>p, at least 0 (default 2, chosen by cross-validation): the short-cut rule. The Ward cost of a merge is multiplied by (square root of the smaller segment's vertex count / length of the common boundary) to the power p, so that a part joined to the rest by a narrow neck (a leg, an arm, a handle) merges after patches that share a long boundary. 0: the plain Ward cost. Ignored by Boundary Density.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumLimbs" command="SetMaximumLimbs" number_of_elements="1" default_values="6">
        <IntRangeDomain name="range" min="0" max="63"/>
        <Documentation>k from 0 to 63 (default 6, chosen by cross-validation): up to k limbs (legs, tails, fingers, handles: each protrusion from its tip to where its cross-section widens into the body, found by the shape's geodesic distances), never more than Number Of Segments minus 1, are kept apart by the merge, so that a smooth leg whose signature matches the body's still comes off at its root. 0: the signature and creases alone. Ignored by Boundary Density.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BoundaryReach" command="SetBoundaryReach" number_of_elements="1" default_values="0.16">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>R, a fraction of the square root of the surface area: after the merge, segment boundaries may move up to R to where they are short and follow concave creases (a graph-cut smoothing of the cell labels; no segment vanishes). 0: the boundaries stay where the merge put them.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BoundarySmoothness" command="SetBoundarySmoothness" number_of_elements="1" default_values="2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Greater than 0 (default 2): how much a boundary's length costs against moving it from where the merge put it (cuts along concave creases cost less); a boundary moves up to about R times the square root of 2 times this value. Used when Boundary Reach is above 0.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ConnectSegments" command="SetConnectSegments" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>On (default): every segment is one edge-connected piece of faces; a segment's smaller pieces join the neighbouring segment they share the longest boundary with, and the point labels follow the cells. Off: each cell takes the majority label of its points, which can leave islands.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Segmentation">
        <Property name="NumberOfSegments"/>
        <Property name="RobustLevel"/>
        <Property name="Level"/>
        <Property name="NumberOfRings"/>
        <Property name="ShortCutExponent"/>
        <Property name="MaximumLimbs"/>
        <Property name="BoundaryReach"/>
        <Property name="BoundarySmoothness"/>
        <Property name="ConnectSegments"/>
      </PropertyGroup>
      <PropertyGroup label="Reading of the paper">
        <Property name="ExemplarMode"/>
        <Property name="MergeCriterion"/>
        <Property name="CreaseWeight"/>
        <Property name="CreaseFactor"/>
        <Property name="Sigma"/>
        <Property name="SelectInputArray"/>
      </PropertyGroup>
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
        source point with its neighbourhood (ExclusionRadius) is excluded unless IncludeSource is on, so that the
        candidates are similar places elsewhere, such as the mirror point on a symmetric shape. Pick the source
        points (Select Points On, then Copy Active Selection on the Selection input) or type their ids.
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
      <DoubleVectorProperty name="ExclusionRadius" command="SetExclusionRadius" number_of_elements="1" default_values="0.05">
        <DoubleRangeDomain name="range" min="0" max="0.5"/>
        <Documentation>Matching within one mesh: vertices within this fraction of the square root of the surface
          area from the source (along mesh edges) are not candidates, so the source's own neighbours do not hide
          similar places elsewhere (the mirror point of a symmetric shape). 0 excludes the source point only. Not
          used with a Source mesh or with Include Source on.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MirrorHandedness" command="SetMirrorHandedness" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>On the same mesh with the robust context: match each source's mirror image (the handedness values of every scale swapped), so that the candidates are its symmetric points rather than same-side neighbours. Off: the source's own handedness. Ignored across two meshes.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="IncludeSource" command="SetIncludeSource" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Matching within one mesh: may the source point and its neighbourhood be candidates (nothing
          is excluded, whatever Exclusion Radius)?</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Source points">
        <Property name="SelectInputArray"/>
        <Property name="SourcePointId"/>
        <Property name="SourcePointIds"/>
      </PropertyGroup>
      <PropertyGroup label="Candidates">
        <Property name="NumberOfCandidates"/>
        <Property name="MergeDistanceFactor"/>
        <Property name="ExclusionRadius"/>
        <Property name="IncludeSource"/>
        <Property name="MirrorHandedness"/>
      </PropertyGroup>
      <OutputPort name="Target" index="0"/>
      <OutputPort name="Candidates" index="1"/>
      <Hints>
        <ShowInMenu category="Laplacian Pyramid"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="SignatureCurves" class="vtkSignatureCurves" label="Signature Curves">
      <Documentation
        long_help="The signature of picked points as curves over the levels: a table with the column Level (1..m) and one column per point, shown in a line chart."
        short_help="Signature of points over the levels (line chart).">
        Compares points the way the paper's Figs. 3 and 4 do: for each point, S_k over the levels k = 1..m of its
        signature. Output: a table of m rows with the int column Level (1..m) and one column "Point &lt;id&gt;" per
        point (a repeated id gives one column), shown in a Line Chart View. Pick the points in a render view (Select
        Points On, then Copy Active Selection on the Selection input) or type their ids in Point Ids. Works on LPS
        (default), HKS and WKS (their samples instead of levels) or any multi-component point array. The chart plots
        against the row index (level - 1) until you choose X Array Name = Level and untick Use Index For X Axis in
        the chart's display properties; Examples/ParaView/gui_tour.py shows how from Python.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"/>
        <Documentation>A mesh carrying a point signature (apply Laplacian Pyramid Signature first).</Documentation>
      </InputProperty>
      <InputProperty name="Selection" command="SetInputConnection" port_index="1">
        <DataTypeDomain name="input_type">
          <DataType value="vtkSelection"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
          <SelectionInput/>
        </Hints>
        <Documentation>Optional: picked points (Select Points On, then Copy Active Selection); they replace Point Ids.</Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputArray" label="Signature" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point signature whose components become the curves: LPS (the default), HKS, WKS or a context signature.</Documentation>
      </StringVectorProperty>
      <IdTypeVectorProperty name="PointIds" command="AddPointId" clean_command="RemoveAllPointIds"
                            repeat_command="1" number_of_elements_per_command="1" number_of_elements="0">
        <Documentation>The points whose curves are output, one column each (used when the Selection input is empty).</Documentation>
      </IdTypeVectorProperty>
      <PropertyGroup label="Points">
        <Property name="SelectInputArray"/>
        <Property name="PointIds"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Laplacian Pyramid"/>
        <View type="XYChartView"/>
        <Plotable/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="BestViewSelector" class="vtkBestViewSelector" label="Best View Selector">
      <Documentation
        long_help="Best-view selection: the viewpoint on a sphere around the mesh that sees the largest sum U of a per-vertex function f."
        short_help="Best view by the sum of f over the visible vertices.">
        U(P) is the sum of f(v) over the vertices visible from P; f is a level of LPS, the rank sum of all levels
        (the paper's Eq. 9) or any point array. The camera sits at c + D d (c, r: centre and half-diagonal of the
        bounding box, D = r / sin(ViewAngle / 2)), looking at c. Visibility (the property of that name) is an exact
        ray cast on meshes of at most 1000 vertices (no rendering) and, above, rendered offscreen (an ID buffer of
        ImageSize pixels): a vertex is visible when one of its triangles shows at its pixel or one of the 8 around
        it. The search scores NumberOfCandidateViews evenly spread views, then refines the best 3 by a pattern
        search until its step is under SearchTolerance degrees. Port 0: the mesh with point arrays Visible and
        ViewFunction (f) and field data BestViewPosition, BestViewFocalPoint, BestViewUp, BestViewAngle,
        BestViewScore, BestViewVisibility (the rule used: 1 ID buffer, 2 ray cast). Port 1: every evaluated viewpoint with its ViewScore. To look through the best view, copy
        these into the render view's camera (Examples/Python/paraview_bestview.py does).
        On a pvserver or pvbatch under mpiexec, after D3 and Extract Surface, it runs distributed without gathering
        the mesh: each rank renders its own triangles, the depth buffers are composited, and every rank scores the
        same views, with the serial run's best view; port 1 is on rank 0 only. The ray cast runs distributed too
        (each rank casts every vertex's ray against its own triangles), with the serial run's views.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1" optional="1"/>
        <Documentation>A triangle mesh with the point array LPS (apply Laplacian Pyramid Signature first), or any point array for View Function = Array.</Documentation>
      </InputProperty>
      <IntVectorProperty name="ViewFunction" command="SetViewFunction" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Level"/>
          <Entry value="1" text="Rank Sum"/>
          <Entry value="2" text="Array"/>
        </EnumerationDomain>
        <Documentation>f(v): Level = level Level of LPS; Rank Sum = the sum over the levels of the vertex's 0-based rank when all vertices are sorted by that level (ties share their mean rank); Array = the point array chosen below.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Level" command="SetLevel" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1" max="200"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="ViewFunction" value="0"/>
        </Hints>
        <Documentation>h, the 1-based level of LPS that View Function = Level sums (at most the signature's Number Of Levels; of the robust signature, level h is S_h+ + S_h-, 1..16).</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="SelectInputArray" label="Array" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="ViewFunction" value="2"/>
        </Hints>
        <Documentation>The one-component point array that View Function = Array sums (e.g. a curvature); ignored otherwise. Multi-component arrays are not listed: set them from Python with Array Component.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ArrayComponent" command="SetArrayComponent" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>The 0-based component of the array used by View Function = Array (for Python and multi-component arrays set through it).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfCandidateViews" command="SetNumberOfCandidateViews" number_of_elements="1" default_values="42">
        <IntRangeDomain name="range" min="1" max="2562"/>
        <Documentation>The evenly spread starting views (a subdivided icosahedron for 12, 42, 162, 642, 2562; else a Fibonacci set).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Exhaustive" command="SetExhaustive" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Score 2562 evenly spread views and no refinement: the reference, about 10 times slower than the default search (8 to 15 times on the bundled meshes).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Visibility" command="SetVisibility" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic"/>
          <Entry value="1" text="ID Buffer"/>
          <Entry value="2" text="Ray Cast"/>
        </EnumerationDomain>
        <Documentation>Which vertices count as visible from a view. Ray Cast: exact, a vertex is visible when no triangle meets the segment from the camera to it (no rendering, no display needed). ID Buffer: rendered, a vertex is visible when one of its triangles shows at its pixel or one of the 8 around it; it misses vertices on silhouettes, which on coarse meshes are a large share of U (the chosen view scored down to 0.92 of the exact best on the bundled teapot). Automatic (default): Ray Cast on meshes of at most 1000 vertices, where a view's ray cast costs at most about 1 ms (a tenth of an ID-buffer frame under software OpenGL, about one on a GPU), else ID Buffer. Under software OpenGL (Xvfb) the ray cast is the cheaper rule up to 40000 vertices and more: choose Ray Cast there. The rule used is the field data BestViewVisibility (1 ID buffer, 2 ray cast).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ImageSize" command="SetImageSize" number_of_elements="1" default_values="512" panel_visibility="advanced">
        <IntRangeDomain name="range" min="16" max="4096"/>
        <Documentation>The side of the square offscreen ID-buffer image, in pixels (unused by the ray cast). Vertices smaller than a pixel may be missed.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ViewAngle" command="SetViewAngle" number_of_elements="1" default_values="30" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="170"/>
        <Documentation>The camera's view angle, in degrees; it also sets the camera distance D = r / sin(ViewAngle / 2).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfSeedViews" command="SetNumberOfSeedViews" number_of_elements="1" default_values="5" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="20"/>
        <Documentation>Extra starting views guessed from the data: the directions from which the 256 largest f are most visible by an exact ray cast, at least 10 degrees apart. They catch narrow peaks of U that the evenly spread views miss. 0: none.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SearchTolerance" command="SetSearchTolerance" number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="90"/>
        <Documentation>The refinement stops when its step, an angle on the sphere of views, is under this many degrees.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UpMode" command="SetUpMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic"/>
          <Entry value="1" text="Reference Up"/>
          <Entry value="2" text="Principal Axis"/>
        </EnumerationDomain>
        <Documentation>Which direction is up in the best view's picture. Automatic: +Z when the mesh is shallowest along Y (Z-up scans, CAD), else +Y. Reference Up: the Reference Up vector. In both the camera is rolled so that this direction points up (a level horizon). Principal Axis: the principal axis of the vertices most aligned with Reference Up, not levelled.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ViewsFromAbove" command="SetViewsFromAbove" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Only viewpoints on the up side of the mesh's centre (views from above, the default); off: the whole sphere, as in the paper. Views from above cost 2.9% of U on average on 14 meshes (0 to 6.1%).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ReferenceUp" command="SetReferenceUp" number_of_elements="3" default_values="0 1 0" panel_visibility="advanced">
        <Documentation>The up direction under Up Mode "Reference Up", and the one the principal axis leans to under "Principal Axis". (0, 0, 1) for Z-up data.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="View function">
        <Property name="ViewFunction"/>
        <Property name="Level"/>
        <Property name="SelectInputArray"/>
        <Property name="ArrayComponent"/>
      </PropertyGroup>
      <PropertyGroup label="Search">
        <Property name="NumberOfCandidateViews"/>
        <Property name="Exhaustive"/>
        <Property name="NumberOfSeedViews"/>
        <Property name="SearchTolerance"/>
      </PropertyGroup>
      <PropertyGroup label="Camera and visibility">
        <Property name="ViewAngle"/>
        <Property name="UpMode"/>
        <Property name="ViewsFromAbove"/>
        <Property name="ReferenceUp"/>
        <Property name="Visibility"/>
        <Property name="ImageSize"/>
      </PropertyGroup>
      <OutputPort name="Mesh" index="0"/>
      <OutputPort name="Views" index="1"/>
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
    <SourceProxy name="ExpatSafeXMLPolyDataReader" class="vtkExpatSafeXMLPolyDataReader"
                 label="Expat-Safe VTP Reader">
      <Documentation
        long_help="Reads VTK XML PolyData (.vtp) files, appended data included, under every libexpat of Debian 12."
        short_help="Reads .vtp files that ParaView's own reader rejects.">
        ParaView 5.11's own .vtp reader cannot read appended data (VTK's default output, ParaView's own saves) once
        Debian's libexpat security update (2.5.0-1+deb12u2 or later) is installed: it reports "not well-formed
        (invalid token)". This reader is VTK's XML PolyData reader with expat's reparse deferral turned off, which
        reads them. Pick it in the dialog ParaView shows when a .vtp file has several readers. Files written by
        this project read with either reader.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The .vtp file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="vtp" file_description="VTK PolyData files (any libexpat)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
