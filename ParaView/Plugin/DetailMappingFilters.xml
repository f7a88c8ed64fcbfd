<!--
  SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
  SPDX-License-Identifier: BSD-3-Clause

  Server-manager proxies of DetailMapping's filters (menu Filters > Detail Mapping) and of
  its image writer. Defaults are the classes' own. (Defaults that follow the input's size,
  through a BoundsDomain, were tried and dropped: a pvpython script that creates a filter on
  an input not yet updated gets an invalid extent, and a negative HeightScale or
  MaxRayDistance.)
-->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">

    <!-- ================================================================= -->
    <SourceProxy name="TangentFrames" class="vtkTangentFrames" label="Tangent Frames">
      <Documentation
        short_help="MikkTSpace tangent frames per point."
        long_help="Computes the MikkTSpace tangent frames that normal maps from Blender, Substance, xNormal and glTF are baked in.">
        Tangent Frames computes, per point, the MikkTSpace tangent frame of a textured
        triangle mesh, identical to the reference implementation: a 4-component point
        array (MikkTSpaceTangents by default) whose xyz is the unit tangent and whose w
        is +1 or -1, with bitangent = w cross(N, T). The input needs 2-component texture
        coordinates; missing point normals are computed (smooth) with a warning. Polygons
        and strips are triangulated; points are split along UV seams and mirror lines so
        that each side keeps its own frame. Detail Mapping's other filters and its
        representation read this array.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>
          A polygonal surface with texture coordinates (and, best, point normals).
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="SplitVertices" command="SetSplitVertices"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Split points whose triangle corners get different frames (UV seams, mirrored
          UVs). Off keeps the points, and each keeps the frame of its first corner: a baked
          normal map then shows creases along seams and mirror lines.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FlipHandedness" command="SetFlipHandedness"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Negate w: for texture coordinates whose V axis runs down the image (glTF,
          DirectX-style assets).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OutputDerivatives" command="SetOutputDerivatives"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Also output the unnormalized surface derivatives dP/du and dP/dv as point arrays
          dPdu and dPdv, which displacement and bump mapping differentiate with.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="TangentsArrayName" command="SetTangentsArrayName"
        number_of_elements="1" default_values="MikkTSpaceTangents" panel_visibility="advanced">
        <Documentation>
          The name of the 4-component tangent array.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="GenerateVTKTangents" command="SetGenerateVTKTangents"
        number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Also write the xyz part as the active 3-component tangents, which VTK's own
          normal mapping (PBR) reads. They have no handedness.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="VTKTangentsArrayName" command="SetVTKTangentsArrayName"
        number_of_elements="1" default_values="Tangents" panel_visibility="advanced">
        <Documentation>
          The name of the 3-component tangents.
        </Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="Detail Mapping"/>
      </Hints>
    </SourceProxy>

    <!-- ================================================================= -->
    <SourceProxy name="WarpByHeightMap" class="vtkPVWarpByHeightMap" label="Warp By Height Map">
      <Documentation
        short_help="Displace a surface along its normals by a height map."
        long_help="Displacement mapping on the CPU: every point moves along its normal by HeightScale (h - MidLevel), with the normals of the displaced surface.">
        Warp By Height Map moves every point P along its normal N to
        P + HeightScale (h - MidLevel) N. The height h comes from a height map (the
        second input, or else the file HeightMapFileName), sampled at the point's texture
        coordinates, or from the point scalars. Integer maps are normalized to [0, 1];
        16-bit and float maps keep their precision. With RecomputeNormals the output
        normals are those of the displaced surface. The displacement is only as fine as
        the mesh: subdivide first for detail between points.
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
        <Documentation>
          A polygonal surface with point normals and texture coordinates.
        </Documentation>
      </InputProperty>
      <InputProperty name="HeightMap" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Documentation>
          The height map: a 2D image (unsigned char, unsigned short, float or double).
          Optional: without it the map is read from HeightMapFileName.
        </Documentation>
        <Hints>
          <Optional/>
        </Hints>
      </InputProperty>
      <StringVectorProperty name="HeightMapFileName" command="SetHeightMapFileName"
        number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Documentation>
          A height map file (PNG, TIFF, EXR, ... anything OpenImageIO reads), used when
          the HeightMap input is not connected.
        </Documentation>
        <Hints>
          <FileChooser extensions="png tif tiff exr hdr jpg jpeg tga pgm" file_description="Height maps"/>
        </Hints>
      </StringVectorProperty>
      <IntVectorProperty name="HeightSource" command="SetHeightSource"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Height Map"/>
          <Entry value="1" text="Point Scalars"/>
        </EnumerationDomain>
        <Documentation>
          Where h comes from: the height map, or the point array Scalars.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="Scalars" command="SetInputArrayToProcess"
        number_of_elements="5" element_types="0 0 0 0 2" animateable="0">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The point array that holds h when HeightSource is Point Scalars.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="HeightSource" value="1"/>
        </Hints>
      </StringVectorProperty>
      <IntVectorProperty name="HeightComponent" command="SetHeightComponent"
        number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="3"/>
        <Documentation>
          The channel of the height map that holds h.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="HeightScale" command="SetHeightScale"
        number_of_elements="1" default_values="1.0">
        <Documentation>
          The displacement of h = 1, in the mesh's units (default 1: a map in [0, 1]
          displaces by up to one unit; scale it to the mesh).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MidLevel" command="SetMidLevel"
        number_of_elements="1" default_values="0.0">
        <Documentation>
          The height that does not move: d = HeightScale (h - MidLevel). 0.5 centres the
          relief of a [0, 1] map on the surface.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Interpolation" command="SetInterpolation"
        number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Nearest"/>
          <Entry value="1" text="Linear"/>
          <Entry value="2" text="Cubic"/>
        </EnumerationDomain>
        <Documentation>
          How the map is sampled between texels (Cubic: Catmull-Rom).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Wrap" command="SetWrap" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Repeat"/>
          <Entry value="1" text="Clamp"/>
          <Entry value="2" text="Mirror"/>
        </EnumerationDomain>
        <Documentation>
          What lies beyond the map's borders.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RecomputeNormals" command="SetRecomputeNormals"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Output the normals of the displaced surface; off passes the input normals
          through.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OutputTangentFrames" command="SetOutputTangentFrames"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Also output the displaced surface's tangent frames (MikkTSpaceTangents, dPdu,
          dPdv), so that Tangent Frames need not run again. Needs RecomputeNormals.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OutputHeight" command="SetOutputHeight"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Output the sampled h as a point array Height.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="TangentsArrayName" command="SetTangentsArrayName"
        number_of_elements="1" default_values="MikkTSpaceTangents" panel_visibility="advanced">
        <Documentation>
          The name of the 4-component tangent array written with OutputTangentFrames.
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="DPduArrayName" command="SetDPduArrayName"
        number_of_elements="1" default_values="dPdu" panel_visibility="advanced">
        <Documentation>
          The name of the dP/du point array, read from the input and written with
          OutputTangentFrames.
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="DPdvArrayName" command="SetDPdvArrayName"
        number_of_elements="1" default_values="dPdv" panel_visibility="advanced">
        <Documentation>
          The name of the dP/dv point array, read from the input and written with
          OutputTangentFrames.
        </Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="Detail Mapping"/>
      </Hints>
    </SourceProxy>

    <!-- ================================================================= -->
    <SourceProxy name="HeightMapToNormalMap" class="vtkHeightMapToNormalMap"
      label="Height Map To Normal Map">
      <Documentation
        short_help="Convert a height map into a tangent-space normal map."
        long_help="Computes the tangent-space normal of every texel of a height map.">
        Height Map To Normal Map computes, for every texel, the unit normal of the surface
        the height map describes when it displaces a flat SurfaceSize rectangle by
        HeightScale h: n = normalize(-s h_u / Sw, -s h_v / Sh, 1), the tangent-space
        normal Detail Mapping decodes. The output is an image of the same extent whose
        3-component point scalars, Normals, hold float unit normals or their encoding
        0.5 n + 0.5 in 8 or 16 bits.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Documentation>
          A 2D height map (unsigned char, unsigned short or float point scalars).
        </Documentation>
      </InputProperty>
      <DoubleVectorProperty name="HeightScale" command="SetHeightScale"
        number_of_elements="1" default_values="1.0">
        <Documentation>
          The world height of h = 1. Negative values turn the relief inside out.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SurfaceSize" command="SetSurfaceSize"
        number_of_elements="2" default_values="1.0 1.0">
        <DoubleRangeDomain name="range" min="0.0 0.0"/>
        <Documentation>
          The world size of the UV square (width, height); both positive.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="HeightComponent" command="SetHeightComponent"
        number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="3"/>
        <Documentation>
          The component of the input scalars that holds the height.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Kernel" command="SetKernel" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Central Difference"/>
          <Entry value="1" text="Sobel"/>
          <Entry value="2" text="Scharr"/>
        </EnumerationDomain>
        <Documentation>
          The derivative kernel; Sobel and Scharr smooth across the derivative direction.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Wrap" command="SetWrap" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Repeat"/>
          <Entry value="1" text="Clamp"/>
          <Entry value="2" text="Mirror"/>
        </EnumerationDomain>
        <Documentation>
          What lies beyond the map's borders (Repeat for tiling maps).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GreenConvention" command="SetGreenConvention"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="OpenGL (+V)"/>
          <Entry value="1" text="DirectX (-V)"/>
        </EnumerationDomain>
        <Documentation>
          The green channel's direction.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OutputEncoding" command="SetOutputEncoding"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Float"/>
          <Entry value="1" text="Unsigned Char"/>
          <Entry value="2" text="Unsigned Short"/>
        </EnumerationDomain>
        <Documentation>
          Float unit normals, or 0.5 n + 0.5 in 8 or 16 bits (for image files).
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Detail Mapping"/>
      </Hints>
    </SourceProxy>

    <!-- ================================================================= -->
    <SourceProxy name="NormalMapToHeightMap" class="vtkNormalMapToHeightMap"
      label="Normal Map To Height Map">
      <Documentation
        short_help="Integrate a tangent-space normal map into a height map."
        long_help="The inverse of Height Map To Normal Map: the least-squares height field of a normal map.">
        Normal Map To Height Map finds the heights whose slopes best match those of a
        tangent-space normal map, in the least-squares sense (a Poisson problem solved by
        conjugate gradients). Heights are determined up to a constant: the smallest is 0.
        Maps that are not integrable give the closest height field there is. The output is
        a float image of the same extent, Height.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Documentation>
          A 2D normal map: 2 or 3 component point scalars, float normals or 8/16-bit
          encoded as 0.5 n + 0.5.
        </Documentation>
      </InputProperty>
      <DoubleVectorProperty name="HeightScale" command="SetHeightScale"
        number_of_elements="1" default_values="1.0">
        <Documentation>
          The world height of h = 1; must not be 0.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SurfaceSize" command="SetSurfaceSize"
        number_of_elements="2" default_values="1.0 1.0">
        <DoubleRangeDomain name="range" min="0.0 0.0"/>
        <Documentation>
          The world size of the UV square (width, height); both positive.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Wrap" command="SetWrap" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Repeat"/>
          <Entry value="1" text="Clamp"/>
          <Entry value="2" text="Mirror"/>
        </EnumerationDomain>
        <Documentation>
          What lies beyond the map's borders; with Repeat the heights tile.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GreenConvention" command="SetGreenConvention"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="OpenGL (+V)"/>
          <Entry value="1" text="DirectX (-V)"/>
        </EnumerationDomain>
        <Documentation>
          The green channel's direction.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Tolerance" command="SetTolerance"
        number_of_elements="1" default_values="1e-8" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0" max="1.0"/>
        <Documentation>
          The solver stops when the residual has shrunk by this factor.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaxIterations" command="SetMaxIterations"
        number_of_elements="1" default_values="20000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>
          The most conjugate-gradient steps.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfIterations" command="GetNumberOfIterations"
        information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>
          The steps the last solve took.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Detail Mapping"/>
      </Hints>
    </SourceProxy>

    <!-- ================================================================= -->
    <SourceProxy name="SeamPreservingDecimation" class="vtkSeamPreservingDecimation"
      label="Seam Preserving Decimation">
      <Documentation
        short_help="Simplify a textured triangle mesh without tearing its UV seams."
        long_help="Edge-collapse simplification (meshoptimizer) that keeps texture seams closed.">
        Seam Preserving Decimation reduces a triangle mesh to about
        TargetNumberOfTriangles triangles with meshoptimizer's quadric edge-collapse
        simplifier, keeping UV seams: the two sides of a seam collapse only together, so
        texture coordinates stay valid. This is the step from a dense mesh to the low-poly
        mesh a normal map is baked for. Every output point is an input point, with all its
        point arrays; cell data are not kept.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>
          A triangle mesh (polygons and strips are triangulated; verts and lines dropped).
        </Documentation>
      </InputProperty>
      <IdTypeVectorProperty name="TargetNumberOfTriangles" command="SetTargetNumberOfTriangles"
        number_of_elements="1" default_values="1000">
        <Documentation>
          How many triangles to aim for.
        </Documentation>
      </IdTypeVectorProperty>
      <DoubleVectorProperty name="MaxError" command="SetMaxError"
        number_of_elements="1" default_values="1.0">
        <DoubleRangeDomain name="range" min="0.0" max="1.0"/>
        <Documentation>
          The largest deformation allowed, relative to the mesh's extent (1: no bound, the
          target count decides).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="LockBorder" command="SetLockBorder"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Keep the points of open borders in place.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Error" command="GetError" information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>
          The deformation of the last run, in the mesh's units.
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Detail Mapping"/>
      </Hints>
    </SourceProxy>

    <!-- ================================================================= -->
    <SourceProxy name="NormalMapBaker" class="vtkNormalMapBaker" label="Normal Map Baker">
      <Documentation
        short_help="Bake a high-poly mesh's normals and heights into maps for a low-poly mesh."
        long_help="Casts rays from the low-poly mesh onto the high-poly mesh and writes a normal map, a height map and a coverage map.">
        Normal Map Baker rasterizes the low-poly mesh in texture space and, from every
        sample, casts a ray both ways along the low-poly normal (at most MaxRayDistance
        each way) onto the high-poly mesh. The output is an image of Resolution texels
        with the point arrays Normals (the high-poly normal, in the low-poly's MikkTSpace
        frame or in object space; the active scalars), Height (the signed distance from
        the low-poly to the high-poly) and Coverage (the fraction of samples that hit).
        The low-poly needs texture coordinates and point normals; its MikkTSpace tangents
        (from Tangent Frames) are computed with a warning when missing. Show the image in
        a render view (colour by Normals without mapping scalars, or by Height), or save
        it with File > Save Data as a Detail Mapping image (PNG, TIFF, EXR).
      </Documentation>
      <InputProperty name="LowPoly" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>
          The mesh the maps are for: triangles with texture coordinates, point normals and,
          best, MikkTSpace tangents.
        </Documentation>
      </InputProperty>
      <InputProperty name="HighPoly" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>
          The detailed mesh whose normals and heights are baked.
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="Resolution" command="SetResolution"
        number_of_elements="2" default_values="512 512">
        <IntRangeDomain name="range" min="1 1" max="16384 16384"/>
        <Documentation>
          The size of the maps in texels.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NormalSpace" command="SetNormalSpace"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Tangent"/>
          <Entry value="1" text="Object"/>
        </EnumerationDomain>
        <Documentation>
          The space the normals are stored in: the low-poly's MikkTSpace frame (decoded
          exactly by Blender, Substance, xNormal and glTF viewers) or object space.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaxRayDistance" command="SetMaxRayDistance"
        number_of_elements="1" default_values="0.1">
        <Documentation>
          How far each way along the low-poly normal a ray looks for the high-poly mesh, in
          the meshes' units; it must be positive. A little more than the largest distance
          between the two surfaces: longer rays can hit the far side of thin parts.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SamplesPerTexel" command="SetSamplesPerTexel"
        number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1" max="16"/>
        <Documentation>
          Supersampling: this many samples squared in each texel.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Padding" command="SetPadding" number_of_elements="1" default_values="4">
        <IntRangeDomain name="range" min="0" max="1024"/>
        <Documentation>
          How many texels around covered regions are filled from their neighbours, so that
          filtering and mipmaps don't bleed the background into seams.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RayEngine" command="SetRayEngine" number_of_elements="1"
        default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Embree"/>
          <Entry value="1" text="Cell Locator"/>
        </EnumerationDomain>
        <Documentation>
          The ray caster: Embree, or VTK's vtkStaticCellLocator (much slower).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OutputTangentFrames" command="SetOutputTangentFrames"
        number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Also output the low-poly frame each texel was baked in (FrameNormals,
          FrameTangents; not unit vectors).
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="TangentsArrayName" command="SetTangentsArrayName"
        number_of_elements="1" default_values="MikkTSpaceTangents" panel_visibility="advanced">
        <Documentation>
          The name of the low-poly's 4-component tangent array.
        </Documentation>
      </StringVectorProperty>
      <IdTypeVectorProperty name="NumberOfRays" command="GetNumberOfRays" information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>
          Rays the last bake cast.
        </Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="NumberOfCoveredTexels" command="GetNumberOfCoveredTexels"
        information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>
          Texels with a hit in the last bake.
        </Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="NumberOfContestedTexels" command="GetNumberOfContestedTexels"
        information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>
          Texels that overlapping UVs contested in the last bake.
        </Documentation>
      </IdTypeVectorProperty>
      <Hints>
        <ShowInMenu category="Detail Mapping"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="writers">
    <!-- ================================================================= -->
    <WriterProxy name="DetailMappingImageWriter" class="vtkOIIOImageWriter"
      label="Detail Mapping image (OpenImageIO)">
      <Documentation
        short_help="Write a 2D image's active scalars through OpenImageIO."
        long_help="Writes height, normal and colour maps to PNG, TIFF, EXR and the other formats OpenImageIO writes.">
        Writes the active point scalars (1 to 4 components) of a 2D image, such as the
        normal map of Normal Map Baker, without any colour-space conversion. BitDepth
        chooses the file's channel type: as the input (0), 8, 16 or 32 (float); integer
        depths clamp floats to [0, 1]: write float normals (Normal Map Baker's) to EXR
        or 32-bit TIFF, or encode them first (Height Map To Normal Map's OutputEncoding).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>
          The file to write; its extension picks the format.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="BitDepth" command="SetBitDepth" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="As the input"/>
          <Entry value="8" text="8-bit"/>
          <Entry value="16" text="16-bit"/>
          <Entry value="32" text="32-bit float"/>
        </EnumerationDomain>
        <Documentation>
          The per-channel type in the file.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <WriterFactory extensions="png tif tiff exr" file_description="Detail Mapping image"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
