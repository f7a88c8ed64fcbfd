  // vtkDetailMappingMapper: derivatives in uniform control flow.
  dmUVdx = dFdx(dmTCoordVSOutput);
  dmUVdy = dFdy(dmTCoordVSOutput);
  dmPositionDx = dFdx(vertexVC.xyz);
  dmPositionDy = dFdy(vertexVC.xyz);
