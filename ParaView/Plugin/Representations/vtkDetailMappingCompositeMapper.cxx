// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDetailMappingCompositeMapper.h"

#include "vtkActor.h"
#include "vtkAlgorithm.h"
#include "vtkCommand.h"
#include "vtkCompositeDataDisplayAttributes.h"
#include "vtkDataObjectTree.h"
#include "vtkDataObjectTreeIterator.h"
#include "vtkHardwareSelector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"

#include <algorithm>

vtkStandardNewMacro(vtkDetailMappingCompositeMapper);

// What a block inherits from the blocks above it.
struct vtkDetailMappingCompositeMapper::BlockState
{
  bool Visible = true;
  bool Pickable = true;
  bool OverridesColor = false;
  vtkColor3d Color;
  bool OverridesOpacity = false;
  double Opacity = 1.0;
};

// One block's mapper, and the actor it renders with where the block overrides the actor's
// colour or opacity.
class vtkDetailMappingCompositeMapper::vtkBlock
{
public:
  vtkNew<vtkDetailMappingMapper> Mapper;
  vtkMTimeType SettingsTime = 0;
  vtkSmartPointer<vtkActor> Actor;
  vtkMTimeType ActorTime = 0;
  bool Used = false;

  // The actor to render with: act itself, or a copy with the block's colour and opacity.
  vtkActor* ActorFor(vtkActor* act, const BlockState& state)
  {
    if (!state.OverridesColor && !state.OverridesOpacity)
    {
      return act;
    }
    const vtkMTimeType time = std::max(act->GetMTime(), act->GetProperty()->GetMTime());
    if (!this->Actor || time > this->ActorTime)
    {
      this->Actor = vtkSmartPointer<vtkActor>::New();
      this->Actor->ShallowCopy(act);
      vtkNew<vtkProperty> property;
      property->DeepCopy(act->GetProperty());
      this->Actor->SetProperty(property);
      this->ActorTime = time;
    }
    vtkProperty* property = this->Actor->GetProperty();
    if (state.OverridesColor)
    {
      property->SetColor(state.Color.GetRed(), state.Color.GetGreen(), state.Color.GetBlue());
    }
    property->SetOpacity(state.OverridesOpacity ? state.Opacity : act->GetProperty()->GetOpacity());
    return this->Actor;
  }
};

//------------------------------------------------------------------------------
vtkDetailMappingCompositeMapper::vtkDetailMappingCompositeMapper() = default;

//------------------------------------------------------------------------------
vtkDetailMappingCompositeMapper::~vtkDetailMappingCompositeMapper()
{
  for (auto& block : this->Blocks)
  {
    delete block.second;
  }
}

//------------------------------------------------------------------------------
vtkMTimeType vtkDetailMappingCompositeMapper::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), this->DetailMapper->GetMTime());
}

//------------------------------------------------------------------------------
int vtkDetailMappingCompositeMapper::GetRenderedTechnique()
{
  return this->LastRendered ? this->LastRendered->Mapper->GetRenderedTechnique()
                            : vtkDetailMappingMapper::NONE;
}

//------------------------------------------------------------------------------
void vtkDetailMappingCompositeMapper::Render(vtkRenderer* ren, vtkActor* act)
{
  this->RenderedList.clear();
  if (ren->GetRenderWindow()->CheckAbortStatus())
  {
    return;
  }
  vtkAlgorithm* producer = this->GetInputAlgorithm();
  if (!producer)
  {
    return;
  }
  if (!this->Static)
  {
    this->InvokeEvent(vtkCommand::StartEvent, nullptr);
    producer->Update();
    this->InvokeEvent(vtkCommand::EndEvent, nullptr);
  }
  vtkDataObject* input = this->GetInputDataObject(0, 0);
  if (!input)
  {
    vtkErrorMacro("No input.");
    return;
  }
  for (auto& block : this->Blocks)
  {
    block.second->Used = false;
  }
  unsigned int flatIndex = 0;
  this->RenderTree(ren, act, input, flatIndex, BlockState());
  // Blocks gone from the input give their graphics resources back.
  for (auto it = this->Blocks.begin(); it != this->Blocks.end();)
  {
    if (it->second->Used)
    {
      ++it;
      continue;
    }
    if (this->LastRendered == it->second)
    {
      this->LastRendered = nullptr;
    }
    it->second->Mapper->ReleaseGraphicsResources(ren->GetRenderWindow());
    delete it->second;
    it = this->Blocks.erase(it);
  }
}

//------------------------------------------------------------------------------
void vtkDetailMappingCompositeMapper::RenderTree(vtkRenderer* ren, vtkActor* act,
  vtkDataObject* block, unsigned int& flatIndex, const BlockState& inherited)
{
  BlockState state = inherited;
  if (vtkCompositeDataDisplayAttributes* attributes = this->GetCompositeDataDisplayAttributes())
  {
    if (attributes->HasBlockVisibility(block))
    {
      state.Visible = attributes->GetBlockVisibility(block);
    }
    if (attributes->HasBlockPickability(block))
    {
      state.Pickable = attributes->GetBlockPickability(block);
    }
    if (attributes->HasBlockColor(block))
    {
      state.OverridesColor = true;
      state.Color = attributes->GetBlockColor(block);
    }
    if (attributes->HasBlockOpacity(block))
    {
      state.OverridesOpacity = true;
      state.Opacity = attributes->GetBlockOpacity(block);
    }
  }
  const unsigned int index = flatIndex++;
  if (auto* tree = vtkDataObjectTree::SafeDownCast(block))
  {
    vtkSmartPointer<vtkDataObjectTreeIterator> children;
    children.TakeReference(tree->NewTreeIterator());
    children->TraverseSubTreeOff();
    children->VisitOnlyLeavesOff();
    children->SkipEmptyNodesOff();
    for (children->InitTraversal(); !children->IsDoneWithTraversal(); children->GoToNextItem())
    {
      if (vtkDataObject* child = children->GetCurrentDataObject())
      {
        this->RenderTree(ren, act, child, flatIndex, state);
      }
      else
      {
        ++flatIndex;
      }
    }
    return;
  }
  auto* leaf = vtkPolyData::SafeDownCast(block);
  if (leaf && leaf->GetNumberOfCells() > 0 && state.Visible)
  {
    this->RenderLeaf(ren, act, leaf, index, state);
  }
}

//------------------------------------------------------------------------------
void vtkDetailMappingCompositeMapper::RenderLeaf(
  vtkRenderer* ren, vtkActor* act, vtkPolyData* leaf, unsigned int flatIndex, const BlockState& state)
{
  vtkHardwareSelector* selector = ren->GetSelector();
  if (selector && !state.Pickable)
  {
    return;
  }
  // Where blocks override opacity the actor renders in both passes (the superclass says it
  // has both kinds of geometry), and each block is drawn in the pass of its own opacity.
  // Elsewhere the actor's passes are the block's.
  vtkCompositeDataDisplayAttributes* attributes = this->GetCompositeDataDisplayAttributes();
  if (!selector && attributes && attributes->HasBlockOpacities())
  {
    const double opacity =
      state.OverridesOpacity ? state.Opacity : act->GetProperty()->GetOpacity();
    if ((opacity < 1.0) != act->IsRenderingTranslucentPolygonalGeometry())
    {
      return;
    }
  }
  vtkBlock*& block = this->Blocks[flatIndex];
  if (!block)
  {
    block = new vtkBlock;
  }
  block->Used = true;
  vtkDetailMappingMapper* mapper = block->Mapper;
  if (block->SettingsTime < this->GetMTime())
  {
    mapper->ShallowCopy(this->DetailMapper);
    // Colouring, clipping planes and the rest of VTK's mapper settings are this mapper's:
    // the superclass's copy, past the detail settings vtkDetailMappingMapper adds.
    mapper->vtkDetailMappingMapper::Superclass::ShallowCopy(this);
    // The input is up to date: Render updated it.
    mapper->StaticOn();
    block->SettingsTime = this->GetMTime();
  }
  if (mapper->GetInputDataObject(0, 0) != leaf)
  {
    mapper->SetInputData(leaf);
  }
  if (selector)
  {
    selector->RenderCompositeIndex(flatIndex);
  }
  mapper->Render(ren, block->ActorFor(act, state));
  this->RenderedList.push_back(leaf);
  this->LastRendered = block;
}

//------------------------------------------------------------------------------
void vtkDetailMappingCompositeMapper::ProcessSelectorPixelBuffers(
  vtkHardwareSelector* sel, std::vector<unsigned int>& pixeloffsets, vtkProp* prop)
{
  for (auto& block : this->Blocks)
  {
    block.second->Mapper->ProcessSelectorPixelBuffers(sel, pixeloffsets, prop);
  }
}

//------------------------------------------------------------------------------
void vtkDetailMappingCompositeMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  for (auto& block : this->Blocks)
  {
    block.second->Mapper->ReleaseGraphicsResources(window);
  }
  this->DetailMapper->ReleaseGraphicsResources(window);
  this->Superclass::ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
void vtkDetailMappingCompositeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Blocks: " << this->Blocks.size() << "\n";
  os << indent << "DetailMapper:\n";
  this->DetailMapper->PrintSelf(os, indent.GetNextIndent());
}
