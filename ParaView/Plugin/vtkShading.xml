<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- paraview.simple names a proxy from its label: VertexNormals(Input=..., Weighting='Area'). -->
    <SourceProxy name="VertexNormals" class="vtkVertexNormals" label="Vertex Normals">
      <Documentation
          short_help="Vertex normals with uniform, area, angle or Max weights."
          long_help="Vertex normals from face normals with a choice of weighting (vtkShading).">
        One unit normal per point, the normalised weighted sum of the normals of the faces around
        it: Uniform, Area (default), Angle (Thuermer and Wuethrich) or Max (exact on spheres). The
        output point array Normals (float, 3 components) is the active normals. Under MPI the
        filter asks its input for one ghost level more than it is asked for, so that the owned
        points of each piece have every face around them.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A polygonal mesh with polygons or triangle strips.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Weighting" command="SetWeighting" number_of_elements="1"
          default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Uniform" />
          <Entry value="1" text="Area" />
          <Entry value="2" text="Angle" />
          <Entry value="3" text="Max" />
        </EnumerationDomain>
        <Documentation>How the face normals around a vertex are weighted.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeCellNormals" command="SetComputeCellNormals"
          number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Also output the unit face normals as cell normals.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="vtkShading" />
      </Hints>
    </SourceProxy>

    <!-- LightVisibility(Input=..., PointLights=[x, y, z, intensity, ...]): light as data. -->
    <SourceProxy name="LightVisibility" class="vtkPVLightVisibility" label="Light Visibility">
      <Documentation
          short_help="Shadows, 1/r^2 irradiance and ambient occlusion of a mesh as arrays."
          long_help="Embree shadow and ambient-occlusion rays from the points or cell centroids of a mesh (vtkShading).">
        The output is the input with the float arrays LightVisibility (one component per light:
        1 lit, 0 shadowed or facing away), Irradiance (the sum over lights of intensity
        max(0, n.l) visibility / r^2) and, with ambient-occlusion samples, AmbientOcclusion (the
        unoccluded fraction of cosine-weighted hemisphere rays). Under MPI every rank receives
        the other ranks' pieces as occluders, so shadows cross piece boundaries.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The receivers: a polygonal mesh (polygons or strips).</Documentation>
      </InputProperty>
      <InputProperty name="Occluders" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Hints>
          <Optional />
        </Hints>
        <Documentation>Optional surfaces that occlude besides the receivers.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="PointLights" command="AddPointLight"
          clean_command="RemoveAllPointLights" repeat_command="1"
          number_of_elements_per_command="4" number_of_elements="4" default_values="0 0 10 1">
        <Documentation>
          Point lights, four numbers each: the position x, y, z and the intensity (falls off as
          intensity / r^2).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DirectionalLights" command="AddDirectionalLight"
          clean_command="RemoveAllDirectionalLights" repeat_command="1"
          number_of_elements_per_command="4" number_of_elements="0">
        <Documentation>
          Directional lights, four numbers each: the direction toward the light x, y, z and the
          intensity (no falloff).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Association" command="SetAssociation" number_of_elements="1"
          default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Points" />
          <Entry value="1" text="Cells" />
        </EnumerationDomain>
        <Documentation>
          Points: at the points with their normals (or area-weighted vertex normals); Cells: at
          the cell centroids with the face normals.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AmbientOcclusionSamples" command="SetAmbientOcclusionSamples"
          number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="1024" />
        <Documentation>Ambient-occlusion rays per point (0: off).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AmbientOcclusionDistance" command="SetAmbientOcclusionDistance"
          number_of_elements="1" default_values="0">
        <Documentation>Length of the AO rays (0: a tenth of the scene's diagonal).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumDistance" command="SetMinimumDistance"
          number_of_elements="1" default_values="1e-6" panel_visibility="advanced">
        <Documentation>r^2 is clamped below at its square (a light on the surface).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ExchangeOccluders" command="SetExchangeOccluders"
          number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Under MPI, every rank receives the other ranks' pieces as occluders (their memory: 24
          bytes a point, 32 a triangle). Off, shadows stop at piece boundaries.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="vtkShading" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="views">
    <!-- CreateView('BlinnPhongRenderView'): the render view, drawn through vtkBlinnPhongPass. -->
    <RenderViewProxy name="BlinnPhongRenderView" class="vtkPVBlinnPhongRenderView"
        label="Blinn-Phong Render View"
        processes="client|renderserver|dataserver"
        base_proxygroup="views" base_proxyname="RenderView">
      <Documentation>
        A render view whose renderer shades with vtkShading's Blinn-Phong pass: per face, per
        vertex or per fragment, with Embree shadows and ambient occlusion. Under MPI every rank
        receives the visible surfaces of the others for its rays, so shadows cross pieces.
      </Documentation>
      <IntVectorProperty name="ShadingFrequency" command="SetShadingFrequency"
          number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Face" />
          <Entry value="1" text="Vertex" />
          <Entry value="2" text="Fragment" />
        </EnumerationDomain>
        <Documentation>Where the Blinn-Phong model is evaluated.</Documentation>
      </IntVectorProperty>
      <!-- Replaces RenderView's Shadows (OSPRay only; vtkPVRenderView::SetShadows is not
           virtual). -->
      <IntVectorProperty name="Shadows" command="SetBlinnPhongShadows" override="1" number_of_elements="1"
          default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Embree shadow rays toward every light.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AmbientOcclusionSamples" command="SetAmbientOcclusionSamples"
          number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="256" />
        <Documentation>Ambient-occlusion rays per shading point (0: off).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AmbientOcclusionDistance" command="SetAmbientOcclusionDistance"
          number_of_elements="1" default_values="0" panel_visibility="advanced">
        <Documentation>Length of the AO rays (0: a tenth of the scene's diagonal).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ExchangeSurfaces" command="SetExchangeSurfaces"
          number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Under MPI, every rank receives the other ranks' visible surfaces for its shadow and AO
          rays (their memory: 24 bytes a point, 32 a triangle). Off, shadows stop at piece
          boundaries.
        </Documentation>
      </IntVectorProperty>
    </RenderViewProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
