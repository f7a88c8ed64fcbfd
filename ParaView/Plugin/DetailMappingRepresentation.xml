<!--
  SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
  SPDX-License-Identifier: BSD-3-Clause

  The "Detail Mapping Surface" representation: ParaView's Surface representation rendered
  by vtkDetailMappingMapper, block by block (vtkDetailMappingRepresentation). It extends the
  representations ParaView gives polygonal data (GeometryRepresentation) and composite data
  (UnstructuredGridRepresentation). Defaults are vtkDetailMappingMapper's own.
-->
<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <RepresentationProxy name="DetailMappingRepresentation"
      class="vtkDetailMappingRepresentation"
      processes="client|renderserver|dataserver"
      base_proxygroup="representations"
      base_proxyname="SurfaceRepresentation">
      <Documentation short_help="Surface with bump, normal, parallax and relief mapping.">
        Renders the surface with vtkDetailMappingMapper: bump, normal, parallax,
        steep-parallax, relief or parallax-occlusion mapping from a height map and/or a
        normal map, in the MikkTSpace frames Tangent Frames computes. The surface needs
        texture coordinates; tangent-space work needs the MikkTSpaceTangents array.
      </Documentation>
      <InputProperty name="HeightMap" command="SetInputConnection" port_index="1"
        null_on_empty="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Documentation>
          The height map from the pipeline (a 2D image), which wins over HeightMapFileName.
        </Documentation>
      </InputProperty>
      <InputProperty name="NormalMap" command="SetInputConnection" port_index="2"
        null_on_empty="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Documentation>
          The normal map from the pipeline (a 2D image, encoded c = 0.5 n + 0.5: Height
          Map To Normal Map's 8- or 16-bit OutputEncoding), which wins over
          NormalMapFileName.
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="Technique" command="SetTechnique"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="None"/>
          <Entry value="1" text="Bump"/>
          <Entry value="2" text="Normal Map"/>
          <Entry value="3" text="Parallax"/>
          <Entry value="4" text="Parallax Offset Limited"/>
          <Entry value="5" text="Steep Parallax"/>
          <Entry value="6" text="Relief"/>
          <Entry value="7" text="Parallax Occlusion"/>
          <Entry value="8" text="Tessellation"/>
        </EnumerationDomain>
        <Documentation>
          How the detail is rendered (vtkDetailMappingMapper's techniques). Tessellation
          needs VTK 9.4 or later: in this ParaView it falls back, with a warning, to Parallax
          Occlusion with depth correction.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="HeightMapFileName" command="SetHeightMapFileName"
        number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Documentation>
          The height map (PNG, TIFF, EXR, ... anything OpenImageIO reads), read on the
          processes that render. Integer maps are normalized to [0, 1]; 16-bit and float maps
          keep their precision. Empty: no height map.
        </Documentation>
        <Hints>
          <FileChooser extensions="png tif tiff exr hdr jpg jpeg tga pgm" file_description="Maps"/>
        </Hints>
      </StringVectorProperty>
      <StringVectorProperty name="NormalMapFileName" command="SetNormalMapFileName"
        number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Documentation>
          The normal map (linear, encoded c = 0.5 n + 0.5, in float files too, as Blender
          and glTF write them; 2, 3 or 4 channels), read on the processes that render.
          Empty: no normal map; the parallax techniques then shade with the height map's
          finite differences.
        </Documentation>
        <Hints>
          <FileChooser extensions="png tif tiff exr hdr jpg jpeg tga pgm" file_description="Maps"/>
        </Hints>
      </StringVectorProperty>
      <DoubleVectorProperty name="HeightScale" command="SetHeightScale"
        number_of_elements="1" default_values="1.0">
        <Documentation>
          The displacement the height map stands for, in the surface's units:
          d = HeightScale (h - MidLevel) along the normal, as Warp By Height Map displaces.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MidLevel" command="SetMidLevel"
        number_of_elements="1" default_values="0.0">
        <Documentation>
          The height that is not displaced.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NormalSpace" command="SetNormalSpace"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Tangent"/>
          <Entry value="1" text="Object"/>
          <Entry value="2" text="World"/>
        </EnumerationDomain>
        <Documentation>
          The space the normal map's normals are in.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GreenConvention" command="SetGreenConvention"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="OpenGL"/>
          <Entry value="1" text="DirectX"/>
        </EnumerationDomain>
        <Documentation>
          Green up (OpenGL: Blender, glTF) or down (DirectX: Substance's default).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MinSteps" command="SetMinSteps"
        number_of_elements="1" default_values="8" panel_visibility="advanced">
        <Documentation>
          The fewest steps of the parallax-occlusion march (seen head-on).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaxSteps" command="SetMaxSteps"
        number_of_elements="1" default_values="32" panel_visibility="advanced">
        <Documentation>
          The most steps of the marches (seen at grazing angles; steep parallax and relief
          always take this many).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RefinementSteps" command="SetRefinementSteps"
        number_of_elements="1" default_values="6" panel_visibility="advanced">
        <Documentation>
          Relief mapping's binary-search steps after its linear search.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SelfShadowing" command="SetSelfShadowing"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Shadows the relief casts on itself, marched towards each light.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="DepthCorrection" command="SetDepthCorrection"
        number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Write the depth of the surface the parallax techniques imitate, so that the
          relief intersects other geometry correctly.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="VertexDisplacement" command="SetVertexDisplacement"
        number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Also move the surface's points along their normals by the height map (needs the
          dPdu and dPdv arrays Tangent Frames outputs), so the outline moves too.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ClipToTextureBounds" command="SetClipToTextureBounds"
        number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Discard the fragments whose marched texture coordinates leave [0, 1], so that the
          silhouette of a textured patch recedes with its relief.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="HeightComponent" command="SetHeightComponent"
        number_of_elements="1" default_values="0" panel_visibility="advanced">
        <Documentation>
          The height map's channel that holds the heights.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Wrap" command="SetWrap"
        number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Repeat"/>
          <Entry value="1" text="Clamp"/>
          <Entry value="2" text="Mirror"/>
        </EnumerationDomain>
        <Documentation>
          How the maps repeat outside [0, 1].
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TessellationEdgeLength" command="SetTessellationEdgeLength"
        number_of_elements="1" default_values="8.0" panel_visibility="advanced">
        <Documentation>
          Tessellation's target edge length, in pixels.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RenderedTechnique" command="GetRenderedTechnique"
        information_only="1" panel_visibility="never">
        <SimpleIntInformationHelper/>
        <Documentation>
          The technique the last block rendered with, after any fallback (the numbers of
          Technique).
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="TangentsArrayName" command="SetTangentsArrayName"
        number_of_elements="1" default_values="MikkTSpaceTangents" panel_visibility="advanced">
        <Documentation>
          The 4-component MikkTSpace tangent array (as Tangent Frames writes it).
        </Documentation>
      </StringVectorProperty>
    </RepresentationProxy>

    <Extension name="GeometryRepresentation">
      <Documentation>
        Adds "Detail Mapping Surface" to GeometryRepresentation's representation types.
      </Documentation>
      <RepresentationType subproxy="DetailMappingRepresentation" text="Detail Mapping Surface"/>
      <SubProxy>
        <Proxy name="DetailMappingRepresentation" proxygroup="representations"
          proxyname="DetailMappingRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation"/>
        <ExposedProperties>
          <PropertyGroup label="Detail Mapping">
            <Property name="Technique"/>
            <Property name="HeightMap"/>
            <Property name="HeightMapFileName"/>
            <Property name="NormalMap"/>
            <Property name="NormalMapFileName"/>
            <Property name="HeightScale"/>
            <Property name="MidLevel"/>
            <Property name="NormalSpace"/>
            <Property name="GreenConvention"/>
            <Property name="MinSteps"/>
            <Property name="MaxSteps"/>
            <Property name="RefinementSteps"/>
            <Property name="SelfShadowing"/>
            <Property name="DepthCorrection"/>
            <Property name="VertexDisplacement"/>
            <Property name="ClipToTextureBounds"/>
            <Property name="HeightComponent"/>
            <Property name="Wrap"/>
            <Property name="TessellationEdgeLength"/>
            <Property name="TangentsArrayName"/>
            <Property name="RenderedTechnique"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                property="Representation" value="Detail Mapping Surface"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>

    <Extension name="UnstructuredGridRepresentation">
      <Documentation>
        Adds "Detail Mapping Surface" to UnstructuredGridRepresentation's representation types.
      </Documentation>
      <RepresentationType subproxy="DetailMappingRepresentation" text="Detail Mapping Surface"/>
      <SubProxy>
        <Proxy name="DetailMappingRepresentation" proxygroup="representations"
          proxyname="DetailMappingRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation"/>
        <ExposedProperties>
          <PropertyGroup label="Detail Mapping">
            <Property name="Technique"/>
            <Property name="HeightMap"/>
            <Property name="HeightMapFileName"/>
            <Property name="NormalMap"/>
            <Property name="NormalMapFileName"/>
            <Property name="HeightScale"/>
            <Property name="MidLevel"/>
            <Property name="NormalSpace"/>
            <Property name="GreenConvention"/>
            <Property name="MinSteps"/>
            <Property name="MaxSteps"/>
            <Property name="RefinementSteps"/>
            <Property name="SelfShadowing"/>
            <Property name="DepthCorrection"/>
            <Property name="VertexDisplacement"/>
            <Property name="ClipToTextureBounds"/>
            <Property name="HeightComponent"/>
            <Property name="Wrap"/>
            <Property name="TessellationEdgeLength"/>
            <Property name="TangentsArrayName"/>
            <Property name="RenderedTechnique"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                property="Representation" value="Detail Mapping Surface"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
