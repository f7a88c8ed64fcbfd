// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkTangentFrames
 * @brief   MikkTSpace tangent frames per point, identical to the reference implementation
 *
 * vtkTangentFrames computes the tangent frames that normal maps are baked in by Blender,
 * Substance, xNormal and glTF pipelines: the MikkTSpace frames of M. S. Mikkelsen,
 * "Simulation of wrinkled surfaces revisited" (MSc thesis, University of Copenhagen, 2008).
 * The input is a vtkPolyData with 2-component texture coordinates and point normals. The
 * output is the same surface with a 4-component float point array (named
 * "MikkTSpaceTangents" by default): xyz is the unit tangent, orthogonal to the normal, and w = +-1
 * with bitangent = w * cross(N, T).
 *
 * The frames are computed per triangle corner exactly as the MikkTSpace reference does
 * on the same triangles: vertices with identical position, normal and texture coordinate
 * are welded, each triangle gets its tangent direction from its texture mapping (and its
 * handedness from the sign of its texture area), the corners around a vertex are grouped
 * across shared edges where the handedness agrees, and each group's tangent is the
 * angle-weighted average of its triangles' tangents projected onto the tangent plane.
 * Triangles with repeated positions or collinear texture coordinates get the frame the
 * reference gives them. Polygons and strips are triangulated first (so the frames are
 * those of the output triangles); verts and lines pass through untouched, as do cell data.
 *
 * Points are split where their corners get different frames (UV seams, mirrored UVs),
 * unless SplitVertices is off; every other point array is copied to the new points. With
 * SplitVertices off each point keeps the frame MikkTSpace gives its first corner (in cell
 * order), so along seams and mirror lines the triangles on the other side are shaded with
 * a frame that is not theirs: a baked normal map then shows visible creases there, and a
 * mirrored half gets the wrong handedness.
 *
 * MikkTSpace assumes the texture's V axis points up the image, as it does in VTK and
 * OpenGL. FlipHandedness negates w: turn it on when the texture coordinates come straight
 * from a file whose V axis runs down the image (glTF, DirectX-style assets), so that the
 * frames match the normal maps made for that convention, or when writing glTF TANGENT
 * attributes from VTK texture coordinates.
 *
 * One flaw of the reference is not reproduced: when it pairs triangles across edges it
 * sorts the edges by their first vertex and then each run by the second vertex, except the
 * last run, so a few edges at the one vertex its weld numbers last can stay unpaired there,
 * splitting that vertex's corners into more groups. Which vertex that is depends on the
 * reference's internal numbering; here every edge is paired, which is what the reference
 * gives at that vertex when the triangles come in another order.
 *
 * Missing point normals are computed (smooth, with vtkPolyDataNormals) with a warning.
 * Corners the reference leaves without a frame (a triangle whose texture area is zero and
 * that no group reaches, or a degenerate triangle at a vertex no other triangle uses) get
 * the reference's default (1, 0, 0, -1); NaN or Inf in the input never reaches the output.
 * Points used by no triangle get (0, 0, 0, 1).
 *
 * In a distributed pipeline (an output of one piece of several) the filter asks its input
 * for one ghost level more than it was asked for, as vtkPPolyDataNormals does, so that the
 * frames of the points on a piece's boundary are those of the whole surface; the ghost
 * cells and points pass to the output, marked in the input's vtkGhostType arrays. An empty
 * piece gives an empty output without a warning.
 *
 * Each of its stages (the weld, the triangles' classification, the fans, the grouping and
 * the frames) is a vtkTimerLog event, "vtkTangentFrames: weld" and so on, recorded while the
 * application has vtkTimerLog's logging on (ParaView's Timer Log lists them).
 *
 * The filter is threaded with vtkSMPTools. Its large work and output arrays are blocks of
 * DetailMappingLargeArray.h (from malloc, on huge pages where Linux offers them); they are
 * freed as VTK's arrays are unless vtkDetailMappingBlockCache::SetLimit() asks to keep some.
 */
#ifndef vtkTangentFrames_h
#define vtkTangentFrames_h

#include "DetailMappingFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class DETAILMAPPINGFILTERS_EXPORT vtkTangentFrames : public vtkPolyDataAlgorithm
{
public:
  static vtkTangentFrames* New();
  vtkTypeMacro(vtkTangentFrames, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The name of the 4-component MikkTSpace tangent array (default "MikkTSpaceTangents"),
   * the array vtkDetailMappingMapper, vtkWarpByHeightMap and vtkNormalMapBaker read. An
   * input array of that name is replaced.
   */
  vtkSetStringMacro(TangentsArrayName);
  vtkGetStringMacro(TangentsArrayName);
  ///@}

  ///@{
  /**
   * Split points whose corners get different frames (default on). See the class
   * description for what is lost when this is off.
   */
  vtkSetMacro(SplitVertices, bool);
  vtkGetMacro(SplitVertices, bool);
  vtkBooleanMacro(SplitVertices, bool);
  ///@}

  ///@{
  /**
   * Also write the xyz part as the active 3-component TANGENTS attribute (default on), named
   * VTKTangentsArrayName (default "Tangents", the name vtkPolyDataTangents gives it). VTK's
   * own consumers read only this one: the PBR normal mapping of vtkOpenGLPolyDataMapper
   * (the "normalTex" texture) and vtkPolyDataTangents' users; it has no handedness, so a
   * mirrored UV half is shaded with the wrong bitangent there. vtkDetailMappingMapper,
   * vtkWarpByHeightMap and vtkNormalMapBaker read the 4-component TangentsArrayName array.
   */
  vtkSetMacro(GenerateVTKTangents, bool);
  vtkGetMacro(GenerateVTKTangents, bool);
  vtkBooleanMacro(GenerateVTKTangents, bool);
  vtkSetStringMacro(VTKTangentsArrayName);
  vtkGetStringMacro(VTKTangentsArrayName);
  ///@}

  ///@{
  /**
   * Negate w (default off): the glTF convention, whose V axis runs down the image.
   */
  vtkSetMacro(FlipHandedness, bool);
  vtkGetMacro(FlipHandedness, bool);
  vtkBooleanMacro(FlipHandedness, bool);
  ///@}

  ///@{
  /**
   * Also output the unnormalized surface derivatives dP/du and dP/dv as 3-component point
   * arrays named "dPdu" and "dPdv" (default off): per point, the angle-weighted average of
   * the derivatives of the triangles whose corners share that point's frame. Displacement
   * and bump mapping differentiate with them.
   */
  vtkSetMacro(OutputDerivatives, bool);
  vtkGetMacro(OutputDerivatives, bool);
  vtkBooleanMacro(OutputDerivatives, bool);
  ///@}

protected:
  vtkTangentFrames();
  ~vtkTangentFrames() override;

  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* TangentsArrayName = nullptr;
  char* VTKTangentsArrayName = nullptr;
  bool SplitVertices = true;
  bool GenerateVTKTangents = true;
  bool FlipHandedness = false;
  bool OutputDerivatives = false;

private:
  vtkTangentFrames(const vtkTangentFrames&) = delete;
  void operator=(const vtkTangentFrames&) = delete;
};

#endif
