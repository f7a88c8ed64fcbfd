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
 * The height and normal maps come from the pipeline (input ports 1 and 2: images, asked for
 * whole on every rank and delivered wherever the surface is rendered) or from files
 * (HeightMapFileName, NormalMapFileName: any image vtkOIIOImageReader reads, 16-bit and
 * float maps at full precision, read on the processes that render, where the file must
 * be); a connected map wins over its file. A file that cannot be read gives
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
#include "vtkImageData.h" // For vtkNew<vtkImageData>
#include "vtkNew.h"       // For vtkNew

#include <string> // For the file names

class vtkDetailMappingMapper;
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
   * Hands the maps of ports 1 and 2 to the view for delivery, and gives the mappers the
   * maps before the view renders.
   */
  int ProcessViewRequest(vtkInformationRequestKey* request_type, vtkInformation* inInfo,
    vtkInformation* outInfo) override;

  /**
   * The input ports of the maps.
   */
  enum MapPorts
  {
    HEIGHT_MAP_PORT = 1,
    NORMAL_MAP_PORT = 2
  };

protected:
  vtkDetailMappingRepresentation();
  ~vtkDetailMappingRepresentation() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkDetailMappingRepresentation(const vtkDetailMappingRepresentation&) = delete;
  void operator=(const vtkDetailMappingRepresentation&) = delete;

  // One map: its port's image, as this process holds it (empty when nothing is connected),
  // and its file.
  struct Map
  {
    int Port;
    std::string FileName;
    vtkNew<vtkImageData> FromPort;
    vtkNew<vtkOIIOImageReader> Reader;
  };
  // The map the mappers use: the port's image as the view delivered it, else the file's,
  // else nullptr.
  vtkImageData* ResolveMap(Map& map, vtkInformation* viewInfo);
  void SetMapFileName(Map& map, const char* name);

  Map HeightMap;
  Map NormalMap;
};

#endif
