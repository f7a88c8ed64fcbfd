// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDetailMappingRepresentation
 * @brief   ParaView's surface representation, rendered with detail mapping
 *
 * vtkDetailMappingRepresentation is ParaView's "Surface" representation whose mappers are
 * vtkDetailMappingCompositeMapper: every block of the surface is rendered by
 * vtkDetailMappingMapper with the settings below, which are that mapper's. Colouring,
 * lighting, block colours and visibility, LOD and parallel compositing are ParaView's.
 *
 * The height and normal maps come from files (HeightMapFileName, NormalMapFileName: any
 * image vtkOIIOImageReader reads, 16-bit and float maps at full precision), read on the
 * processes that render, where the file must be. A file that cannot be read gives
 * vtkOIIOImageReader's error, and the mapper then renders without that map (its fallback,
 * with its warning). The surface needs texture coordinates and, for tangent-space work, the
 * MikkTSpace tangents Tangent Frames writes.
 *
 * @sa vtkDetailMappingMapper vtkDetailMappingCompositeMapper
 */
#ifndef vtkDetailMappingRepresentation_h
#define vtkDetailMappingRepresentation_h

#include "DetailMappingParaViewRepresentationsModule.h" // For export macro
#include "vtkGeometryRepresentationWithFaces.h"
#include "vtkNew.h" // For vtkNew

#include <string> // For the file names

class vtkDetailMappingMapper;
class vtkImageData;
class vtkOIIOImageReader;

class DETAILMAPPINGPARAVIEWREPRESENTATIONS_EXPORT vtkDetailMappingRepresentation
  : public vtkGeometryRepresentationWithFaces
{
public:
  static vtkDetailMappingRepresentation* New();
  vtkTypeMacro(vtkDetailMappingRepresentation, vtkGeometryRepresentationWithFaces);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * vtkDetailMappingMapper's settings, for both the full and the LOD mapper.
   */
  void SetTechnique(int technique);
  void SetHeightScale(double scale);
  void SetMidLevel(double level);
  void SetHeightComponent(int component);
  void SetWrap(int wrap);
  void SetNormalSpace(int space);
  void SetGreenConvention(int convention);
  void SetMinSteps(int steps);
  void SetMaxSteps(int steps);
  void SetRefinementSteps(int steps);
  void SetSelfShadowing(bool shadowing);
  void SetDepthCorrection(bool correction);
  void SetVertexDisplacement(bool displacement);
  void SetClipToTextureBounds(bool clip);
  void SetTessellationEdgeLength(double pixels);
  void SetTangentsArrayName(const char* name);
  ///@}

  ///@{
  /**
   * The height and normal map files (default: none). An empty name means no map.
   */
  void SetHeightMapFileName(const char* name);
  void SetNormalMapFileName(const char* name);
  ///@}

  /**
   * The mapper whose settings the blocks copy (the full-resolution one).
   */
  vtkDetailMappingMapper* GetDetailMapper();

  /**
   * The technique the last block rendered used, after any fallback.
   */
  int GetRenderedTechnique();

  /**
   * Reads the maps before the view renders.
   */
  int ProcessViewRequest(vtkInformationRequestKey* request_type, vtkInformation* inInfo,
    vtkInformation* outInfo) override;

protected:
  vtkDetailMappingRepresentation();
  ~vtkDetailMappingRepresentation() override;

private:
  vtkDetailMappingRepresentation(const vtkDetailMappingRepresentation&) = delete;
  void operator=(const vtkDetailMappingRepresentation&) = delete;

  // The image a map file gives, or nullptr for no file or one that did not read.
  static vtkImageData* ReadMap(vtkOIIOImageReader* reader, const std::string& fileName);

  std::string HeightMapFileName;
  std::string NormalMapFileName;
  vtkNew<vtkOIIOImageReader> HeightMapReader;
  vtkNew<vtkOIIOImageReader> NormalMapReader;
};

#endif
