// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVWarpByHeightMap.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkOIIOImageReader.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkPVWarpByHeightMap);

//------------------------------------------------------------------------------
vtkPVWarpByHeightMap::vtkPVWarpByHeightMap() = default;

//------------------------------------------------------------------------------
vtkPVWarpByHeightMap::~vtkPVWarpByHeightMap()
{
  this->SetHeightMapFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkPVWarpByHeightMap::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const bool fromFile = inputVector[1]->GetNumberOfInformationObjects() == 0 &&
    this->GetHeightSource() == TEXTURE && this->HeightMapFileName && *this->HeightMapFileName;
  if (!fromFile)
  {
    return this->Superclass::RequestData(request, inputVector, outputVector);
  }
  this->Reader->SetFileName(this->HeightMapFileName);
  this->Reader->Update();
  if (this->Reader->GetErrorCode() != 0)
  {
    vtkErrorMacro(<< "Cannot read the height map \"" << this->HeightMapFileName
                  << "\" (see the reader's message above). The output is empty.");
    vtkDataObject::GetData(outputVector)->Initialize();
    return 0;
  }
  // The superclass reads the map from port 1's information: give it one that holds the
  // file's image.
  vtkNew<vtkInformation> mapInfo;
  mapInfo->Set(vtkDataObject::DATA_OBJECT(), this->Reader->GetOutput());
  vtkNew<vtkInformationVector> mapVector;
  mapVector->Append(mapInfo);
  vtkInformationVector* inputs[2] = { inputVector[0], mapVector };
  return this->Superclass::RequestData(request, inputs, outputVector);
}

//------------------------------------------------------------------------------
void vtkPVWarpByHeightMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HeightMapFileName: "
     << (this->HeightMapFileName ? this->HeightMapFileName : "(none)") << "\n";
}
