// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVWarpByHeightMap
 * @brief   vtkWarpByHeightMap for ParaView: the height map from port 1 or from a file
 *
 * vtkPVWarpByHeightMap is vtkWarpByHeightMap with the height map from a file,
 * HeightMapFileName (any image vtkOIIOImageReader reads; 16-bit and float maps keep their
 * precision), used when nothing is connected to port 1; a connected map wins over the file.
 *
 * @sa vtkWarpByHeightMap vtkOIIOImageReader
 */
#ifndef vtkPVWarpByHeightMap_h
#define vtkPVWarpByHeightMap_h

#include "DetailMappingParaViewFiltersModule.h" // For export macro
#include "vtkNew.h"                             // For vtkNew
#include "vtkWarpByHeightMap.h"

class vtkOIIOImageReader;

class DETAILMAPPINGPARAVIEWFILTERS_EXPORT vtkPVWarpByHeightMap : public vtkWarpByHeightMap
{
public:
  static vtkPVWarpByHeightMap* New();
  vtkTypeMacro(vtkPVWarpByHeightMap, vtkWarpByHeightMap);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The height map file, read when port 1 has no connection (default: none).
   */
  vtkSetStringMacro(HeightMapFileName);
  vtkGetStringMacro(HeightMapFileName);
  ///@}

protected:
  vtkPVWarpByHeightMap();
  ~vtkPVWarpByHeightMap() override;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkPVWarpByHeightMap(const vtkPVWarpByHeightMap&) = delete;
  void operator=(const vtkPVWarpByHeightMap&) = delete;

  char* HeightMapFileName = nullptr;
  vtkNew<vtkOIIOImageReader> Reader;
};

#endif
