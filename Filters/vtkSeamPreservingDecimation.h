// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSeamPreservingDecimation
 * @brief   simplify a textured triangle mesh without tearing its UV seams
 *
 * vtkSeamPreservingDecimation reduces a triangle mesh to about TargetNumberOfTriangles
 * triangles with meshoptimizer's edge-collapse simplifier (quadric error metric), the
 * step between a dense mesh and the low-poly one a normal map is baked for. Texture seams
 * are kept: points that share a position but not their attributes (the two sides of a UV
 * seam, as vtkTangentFrames or any exporter splits them) collapse only along the seam and
 * together, so the simplified mesh is as closed as the original and its texture
 * coordinates stay valid. VTK's vtkQuadricDecimation needs a welded mesh, and welding
 * merges the two sides of every seam.
 *
 * Every output point is an input point: all point arrays are copied for the points that
 * remain (texture coordinates, normals, ...). Cell data are not kept (the triangles are
 * new). Polygons and strips are triangulated first; verts and lines are dropped. Triangles
 * that collapse to no area (around a pole of a UV sphere, whose copies of the pole point
 * all survive) are removed, so the count can end below the target.
 *
 * meshoptimizer 0.18 does not look at texture coordinates when it collapses: on curved
 * charts an occasional triangle can fold over in UV space (one in 1,600 on the tests'
 * displaced sphere).
 *
 * MaxError bounds the deformation relative to the mesh's extent (default 1: no bound, the
 * target count decides); simplification also stops early where topology forbids more
 * collapses. GetError() reports the deformation reached, in the mesh's units. With
 * LockBorder on, points on open borders don't move.
 *
 * In a distributed run (the output asked for one piece of several), each piece simplifies
 * the cells it owns (ghost cells are dropped) to its share of TargetNumberOfTriangles, in
 * proportion to its triangles among all ranks' (vtkMultiProcessController's global
 * controller; every rank must execute), with its open borders locked: the partition
 * boundary stays where it is on both sides and the pieces still meet, at the price of more
 * triangles along it than a serial run leaves. The output has no ghost cells; a filter
 * downstream that needs them (Tangent Frames) asks for them through a ghost-cell generator.
 */
#ifndef vtkSeamPreservingDecimation_h
#define vtkSeamPreservingDecimation_h

#include "DetailMappingFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class DETAILMAPPINGFILTERS_EXPORT vtkSeamPreservingDecimation : public vtkPolyDataAlgorithm
{
public:
  static vtkSeamPreservingDecimation* New();
  vtkTypeMacro(vtkSeamPreservingDecimation, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * How many triangles to aim for (default 1000).
   */
  vtkSetClampMacro(TargetNumberOfTriangles, vtkIdType, 1, VTK_ID_MAX);
  vtkGetMacro(TargetNumberOfTriangles, vtkIdType);
  ///@}

  ///@{
  /**
   * The largest deformation allowed, relative to the mesh's extent (default 1).
   */
  vtkSetClampMacro(MaxError, double, 0.0, 1.0);
  vtkGetMacro(MaxError, double);
  ///@}

  ///@{
  /**
   * Keep the points of open borders in place (default off).
   */
  vtkSetMacro(LockBorder, bool);
  vtkGetMacro(LockBorder, bool);
  vtkBooleanMacro(LockBorder, bool);
  ///@}

  /**
   * The deformation of the last run, in the mesh's units.
   */
  vtkGetMacro(Error, double);

protected:
  vtkSeamPreservingDecimation() = default;
  ~vtkSeamPreservingDecimation() override = default;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  vtkIdType TargetNumberOfTriangles = 1000;
  double MaxError = 1.0;
  bool LockBorder = false;
  double Error = 0.0;

private:
  vtkSeamPreservingDecimation(const vtkSeamPreservingDecimation&) = delete;
  void operator=(const vtkSeamPreservingDecimation&) = delete;
};

#endif
