<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <!-- ParaView's unstructured volume representation with vtkNNSProjectedTetrahedraMapper
         as its mapper, and the sort, opacity and colour methods as properties. -->
    <RepresentationProxy name="NNSVolumeRepresentation"
      class="vtkNNSUnstructuredGridVolumeRepresentation"
      processes="client|renderserver|dataserver"
      si_class="vtkSIUnstructuredGridVolumeRepresentationProxy"
      base_proxygroup="representations"
      base_proxyname="UnstructuredGridVolumeRepresentation">
      <Documentation>Volume rendering of unstructured grids by projected tetrahedra with the
        exact NNS visibility sort and texture-lookup opacity (Stein, Becker and Max 1994), the
        transfer functions pre-integrated along each ray by default.</Documentation>
      <StringVectorProperty name="VolumeMapperNames" command="GetVolumeMapperNames"
        information_only="1">
        <StringArrayHelper />
      </StringVectorProperty>
      <StringVectorProperty name="SelectMapper" command="SetActiveVolumeMapper"
        number_of_elements="1" override="1">
        <Documentation>The volume mapper: vtkNNSProjectedTetrahedraMapper (the first, and the
          default) or one of those this ParaView registers.</Documentation>
        <StringListDomain name="list">
          <RequiredProperties>
            <Property name="VolumeMapperNames" function="ArrayList" />
          </RequiredProperties>
        </StringListDomain>
      </StringVectorProperty>
      <IntVectorProperty name="SortMethod" command="SetSortMethod" default_values="0"
        number_of_elements="1">
        <Documentation>How the cells are ordered: Exact (default), the paper's NNS list
          algorithm, or rough (rearmost Z only).</Documentation>
        <EnumerationDomain name="enum">
          <Entry value="0" text="Exact" />
          <Entry value="1" text="NNS list" />
          <Entry value="2" text="Rough" />
        </EnumerationDomain>
      </IntVectorProperty>
      <IntVectorProperty name="UseExteriorSpace" command="SetUseExteriorSpace"
        default_values="1" number_of_elements="1" panel_visibility="advanced">
        <Documentation>Exact sort only: order the cells on the mesh's outside, cavities and
          sliding interfaces through the convex pieces of the empty space, cut once per input
          (fast in every view); off, such cells are compared by the paper's tests in every
          view.</Documentation>
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <IntVectorProperty name="OpacityMethod" command="SetOpacityMethod" default_values="1"
        number_of_elements="1">
        <Documentation>Opacity across each projected tetrahedron.</Documentation>
        <EnumerationDomain name="enum">
          <Entry value="0" text="Linear (Shirley-Tuckman)" />
          <Entry value="1" text="Texture lookup" />
          <Entry value="2" text="Exact" />
        </EnumerationDomain>
      </IntVectorProperty>
      <IntVectorProperty name="ColorMethod" command="SetColorMethod" default_values="3"
        number_of_elements="1">
        <Documentation>Colour at the thick vertex, per fragment, or pre-integrated: the
          transfer functions applied along each ray (exact for piecewise-linear functions;
          the default, see docs/correctness.md and docs/benchmarks.md).</Documentation>
        <EnumerationDomain name="enum">
          <Entry value="0" text="Average (Shirley-Tuckman)" />
          <Entry value="1" text="Williams-Max" />
          <Entry value="2" text="Per fragment (exact)" />
          <Entry value="3" text="Pre-integrated (exact transfer function)" />
        </EnumerationDomain>
      </IntVectorProperty>
      <DoubleVectorProperty name="CurvedTolerance" command="SetCurvedTolerance"
        default_values="0.005" number_of_elements="1">
        <Documentation>Quadratic, Lagrange and Bézier cells are subdivided into linear ones
          until their geometry and scalar are within this fraction of the cell's size and of
          the scalar range (as Tessellate's chord and field errors).</Documentation>
        <DoubleRangeDomain name="range" min="0.0001" max="1" />
      </DoubleVectorProperty>
    </RepresentationProxy>

    <Extension name="UnstructuredGridRepresentation">
      <Documentation>Adds the "NNS Volume" representation.</Documentation>
      <RepresentationType subproxy="NNSVolumeRepresentation" text="NNS Volume" />
      <SubProxy>
        <Proxy name="NNSVolumeRepresentation" proxygroup="representations"
          proxyname="NNSVolumeRepresentation" />
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
          <Exception name="SelectMapper" />
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="NNS Volume Rendering">
            <Property name="SortMethod" />
            <Property name="UseExteriorSpace" panel_visibility="advanced" />
            <Property name="OpacityMethod" />
            <Property name="ColorMethod" />
            <Property name="CurvedTolerance" />
            <Property name="SelectMapper" exposed_name="NNSSelectMapper"
              panel_visibility="advanced" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                property="Representation" value="NNS Volume" />
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="NNSVisibilityOrder" class="vtkNNSVisibilityOrder"
      label="NNS Visibility Order">
      <Documentation short_help="Each cell's place in the exact back-to-front order.">
        Adds the cell arrays VisibilityRank (position in the back-to-front order, -1 for
        cells that cannot be sorted) and VisibilityCycle (1 for cells in a broken cycle)
        for a camera given by position, focal point, view up and view angle (position equal
        to the focal point: looking down -z at the data's centre).</Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid" />
        </DataTypeDomain>
      </InputProperty>
      <DoubleVectorProperty name="CameraPosition" command="SetCameraPosition"
        number_of_elements="3" default_values="0 0 0" />
      <DoubleVectorProperty name="CameraFocalPoint" command="SetCameraFocalPoint"
        number_of_elements="3" default_values="0 0 0" />
      <DoubleVectorProperty name="CameraViewUp" command="SetCameraViewUp"
        number_of_elements="3" default_values="0 1 0" />
      <DoubleVectorProperty name="CameraViewAngle" command="SetCameraViewAngle"
        number_of_elements="1" default_values="30" />
      <IntVectorProperty name="CameraParallelProjection" command="SetCameraParallelProjection"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Exact" />
          <Entry value="1" text="NNS list" />
          <Entry value="2" text="Rough" />
        </EnumerationDomain>
      </IntVectorProperty>
      <DoubleVectorProperty name="ToleranceFloor" command="SetToleranceFloor"
        number_of_elements="1" default_values="1e-6" panel_visibility="advanced" />
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
