// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
  // vtkDetailMappingMapper: move the texture coordinates to where the view ray meets the
  // relief and perturb the normal there; VTK's lighting and textures below use both.
  dmSurface = dmBuildFrame(DM_FRAME_NORMAL, vertexVC.xyz);
  dmSurfaceUV = dmDetailTCoord(dmTCoordVSOutput, dmSurface);
#ifdef DM_CLIP_TO_TEXTURE_BOUNDS
  // The view ray left the texture's domain before it met the relief: nothing is there.
  if (any(lessThan(dmSurfaceUV, vec2(0.0))) || any(greaterThan(dmSurfaceUV, vec2(1.0))))
  {
    discard;
  }
#endif
  normalVCVSOutput = dmShadingNormal(dmSurfaceUV, dmSurface);
#ifdef DM_OVERRIDE_TCOORD
  tcoordVCVSOutput = dmSurfaceUV;
#endif
#ifdef DM_DEPTH_CORRECTION
  {
    // The visible point lies dmSurfaceHeight above the polygon, along the view ray.
    vec3 toEye = dmCameraParallel == 1 ? vec3(0.0, 0.0, 1.0) : normalize(-vertexVC.xyz);
    vec3 visible = vertexVC.xyz + toEye * (dmSurfaceHeight / max(dmSurface.View.z, dmMinViewZ));
    vec4 clip = dmVCDCMatrix * vec4(visible, 1.0);
    gl_FragDepth = clamp(0.5 * clip.z / clip.w + 0.5, 0.0, 1.0);
  }
#endif
