// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDetailMappingCompositeMapper
 * @brief   composite-data mapper that renders every block with vtkDetailMappingMapper
 *
 * vtkDetailMappingCompositeMapper renders multiblock and partitioned data block by block,
 * each non-empty poly-data leaf with a vtkDetailMappingMapper of its own: that mapper's
 * detail settings come from GetDetailMapper() (set them there), its colouring settings
 * (scalar visibility, colour array, lookup table, ...) from this mapper. Blocks honour
 * vtkCompositeDataDisplayAttributes' visibility, colour and opacity, inherited down the
 * tree as vtkCompositePolyDataMapper2 inherits them, and hardware selection sees each
 * block's flat index.
 *
 * vtkCompositePolyDataMapper2 batches blocks into helpers (vtkCompositeMapperHelper2, a
 * vtkOpenGLPolyDataMapper of its own) that the detail mapper cannot also be, so this mapper
 * replaces Render with one detail mapper per block; it keeps the superclass's inputs,
 * bounds, block attributes and translucency tests.
 *
 * @sa vtkDetailMappingMapper vtkDetailMappingRepresentation vtkCompositePolyDataMapper2
 */
#ifndef vtkDetailMappingCompositeMapper_h
#define vtkDetailMappingCompositeMapper_h

#include "DetailMappingParaViewRepresentationsModule.h" // For export macro
#include "vtkCompositePolyDataMapper2.h"
#include "vtkDetailMappingMapper.h" // For vtkNew<vtkDetailMappingMapper>
#include "vtkNew.h"                 // For vtkNew

#include <map>    // For the per-block mappers
#include <vector> // For ProcessSelectorPixelBuffers

class DETAILMAPPINGPARAVIEWREPRESENTATIONS_EXPORT vtkDetailMappingCompositeMapper
  : public vtkCompositePolyDataMapper2
{
public:
  static vtkDetailMappingCompositeMapper* New();
  vtkTypeMacro(vtkDetailMappingCompositeMapper, vtkCompositePolyDataMapper2);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The mapper whose detail settings (technique, maps, scales, steps, ...) every block's
   * mapper copies. Its input and colouring settings are not used.
   */
  vtkDetailMappingMapper* GetDetailMapper() { return this->DetailMapper; }

  /**
   * The technique the block rendered last rendered (vtkDetailMappingMapper::Techniques),
   * after any fallback; NONE before the first render.
   */
  int GetRenderedTechnique();

  void Render(vtkRenderer* ren, vtkActor* act) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;
  void ProcessSelectorPixelBuffers(
    vtkHardwareSelector* sel, std::vector<unsigned int>& pixeloffsets, vtkProp* prop) override;
  vtkMTimeType GetMTime() override;

protected:
  vtkDetailMappingCompositeMapper();
  ~vtkDetailMappingCompositeMapper() override;

private:
  vtkDetailMappingCompositeMapper(const vtkDetailMappingCompositeMapper&) = delete;
  void operator=(const vtkDetailMappingCompositeMapper&) = delete;

  struct BlockState;
  void RenderTree(vtkRenderer* ren, vtkActor* act, vtkDataObject* block, unsigned int& flatIndex,
    const BlockState& inherited);
  void RenderLeaf(vtkRenderer* ren, vtkActor* act, vtkPolyData* leaf, unsigned int flatIndex,
    const BlockState& state);

  vtkNew<vtkDetailMappingMapper> DetailMapper;
  class vtkBlock;
  std::map<unsigned int, vtkBlock*> Blocks;
  vtkBlock* LastRendered = nullptr;
};

#endif
