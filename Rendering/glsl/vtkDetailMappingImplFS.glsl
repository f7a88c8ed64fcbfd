  // vtkDetailMappingMapper: move the texture coordinates to where the view ray meets the
  // relief and perturb the normal there; VTK's lighting and textures below use both.
  {
    dmFrame dmF = dmBuildFrame(normalVCVSOutput, vertexVC.xyz);
    vec2 dmUV = dmDetailTCoord(dmTCoordVSOutput, dmF);
    normalVCVSOutput = dmShadingNormal(dmUV, dmF);
#ifdef DM_OVERRIDE_TCOORD
    tcoordVCVSOutput = dmUV;
#endif
  }
