// vtkDetailMappingMapper, vertex stage declarations: the mesh's own texture coordinates,
// its MikkTSpace tangents and, when the mesh has them, the unnormalized dP/du and dP/dv.
in vec2 dmTCoordMC;
out vec2 dmTCoordVSOutput;
// model to view for vectors that transform like positions (no VBO shift and scale)
uniform mat3 dmMCVCVectorMatrix;
#ifdef DM_TANGENTS
in vec4 tangentMC4;
out vec4 dmTangentVCVSOutput;
#endif
#ifdef DM_DERIVATIVES
in vec3 dPduMC;
in vec3 dPdvMC;
out vec3 dmDPduVCVSOutput;
out vec3 dmDPdvVCVSOutput;
#endif
