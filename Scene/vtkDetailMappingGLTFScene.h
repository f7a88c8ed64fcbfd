// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDetailMappingGLTFScene
 * @brief   switches a scene that vtkGLTFImporter filled to vtkDetailMappingMapper
 *
 * VTK's glTF importer loads a material's normalTexture as the property's "normalTex", which
 * VTK's own PBR shading decodes in the frame of vtkPolyDataTangents, without the handedness
 * of mirrored UVs. Apply() replaces, for every actor whose property has a "normalTex"
 * texture, the actor's mapper by a vtkDetailMappingMapper (NORMAL_MAP, tangent space, the
 * texture's image as its NormalMap) on a copy of the surface with MikkTSpace frames from
 * vtkTangentFrames, as glTF prescribes when a primitive has no TANGENT attribute. A TANGENT
 * attribute the file has is replaced by these frames (a compliant exporter wrote the same).
 *
 * Texture coordinates: glTF's (0, 0) is the top-left corner of an image, VTK's the
 * bottom-left. The importer (VTK 9.1 and later) keeps the file's coordinates and flips them
 * at render time with the actor's vtkProp::GeneralTextureTransform key. Apply() bakes that
 * transform (or, without the key, the flip v' = 1 - v) into the copy's texture coordinates
 * and removes the key, so that the normal map and the base colour, metallic-roughness and
 * emissive textures, which stay on the property under PBR, all sample the same texel. The
 * frames are computed on the flipped coordinates, which is the same as FlipHandedness on
 * the file's coordinates.
 *
 * The UV set: a normalTexture's texCoord n names the primitive's TEXCOORD_n. The importer
 * makes TEXCOORD_0 the active texture coordinates in VTK 9.1 (in 9.7, the set of the first
 * of the base colour, emissive, normal, occlusion and metallic-roughness textures).
 * Apply(vtkGLTFImporter*) matches each of the importer's actors to its mesh and primitive
 * (the importer's own order of nodes and primitives, checked against each primitive's
 * number of vertices) and, where a material's textures name a set other than 0, reads the
 * primitive's TEXCOORD_n from the file with vtkGLTFDocumentLoader and makes it, flipped as
 * above, the copy's texture coordinates: the normal map and vtkTangentFrames use the set the
 * normal texture names. vtkDetailMappingMapper reads all of an actor's textures with one
 * set, so where the base colour, metallic-roughness, occlusion or emissive texture names
 * another set than the normal texture, a warning says that these are read with the normal
 * texture's set too. Apply(vtkRenderer*) knows no file and uses the actors' active texture
 * coordinates.
 *
 * The normal texture's scale (the property's NormalScale, which the importer sets) is applied
 * to the map as glTF does: normalize((2 c - 1) * (scale, scale, 1)), into a float copy.
 *
 * Apply(vtkGLTFImporter*) first reads the importer's file (its metadata) and reports what the
 * importer drops silently or with a terse message: image files that are missing (the
 * importer then loads nothing), and normal textures whose UV set (texCoord) the primitive
 * lacks; such an actor is left as VTK rendered it. A primitive without normals gets smooth
 * normals (vtkPolyDataNormals) and a warning.
 */
#ifndef vtkDetailMappingGLTFScene_h
#define vtkDetailMappingGLTFScene_h

#include "DetailMappingSceneModule.h" // For export macro
#include "vtkObject.h"

class vtkGLTFImporter;
class vtkRenderer;

class DETAILMAPPINGSCENE_EXPORT vtkDetailMappingGLTFScene : public vtkObject
{
public:
  static vtkDetailMappingGLTFScene* New();
  vtkTypeMacro(vtkDetailMappingGLTFScene, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Checks the importer's file, matches the importer's actors to the file's primitives for
   * their UV sets (see the class description), then switches the actors of the renderer it
   * filled. Call it after the importer's Update(). Returns the number of actors switched.
   */
  int Apply(vtkGLTFImporter* importer);

  /**
   * Switches every actor of the renderer whose property has a "normalTex" texture and whose
   * mapper is a vtkPolyDataMapper, with the actor's active texture coordinates (the file is
   * unknown here: a normal texture on another UV set needs Apply(vtkGLTFImporter*)). Returns
   * the number of actors switched.
   */
  int Apply(vtkRenderer* renderer);

  /**
   * For a file without a camera, a front view of the whole scene; for one without lights, a
   * light from the upper left that follows the camera, so that the relief shows. What the
   * GLTFViewer example and `detailmap render` show.
   */
  static void AddDefaultViewAndLight(vtkGLTFImporter* importer, vtkRenderer* renderer);

  /**
   * The number of actors the last Apply switched.
   */
  vtkGetMacro(NumberOfSwitchedActors, int);

protected:
  vtkDetailMappingGLTFScene();
  ~vtkDetailMappingGLTFScene() override;

  int NumberOfSwitchedActors = 0;

private:
  struct UVSets;
  // Switches the renderer's actors; `sets` (may be null) holds what Apply(vtkGLTFImporter*)
  // learned of each imported actor's primitive.
  int Switch(vtkRenderer* renderer, const UVSets* sets);

  vtkDetailMappingGLTFScene(const vtkDetailMappingGLTFScene&) = delete;
  void operator=(const vtkDetailMappingGLTFScene&) = delete;
};

#endif
