// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// The ending the C++ examples share: once the first frame is drawn, write it to `output`
// (when one is given), or compare it with the -V baseline (when run as a regression test),
// or hand the window over to the user.
#ifndef ExampleOutput_h
#define ExampleOutput_h

#include "vtkOIIOImageWriter.h"

#include "vtkNew.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkWindowToImageFilter.h"

#include <cstdlib>
#include <string>

inline int FinishExample(vtkRenderWindow* window, vtkRenderWindowInteractor* interactor,
  const std::string& output, int argc, char* argv[])
{
  if (!output.empty())
  {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->ReadFrontBufferOff();
    vtkNew<vtkOIIOImageWriter> writer;
    writer->SetInputConnection(grab->GetOutputPort());
    writer->SetFileName(output.c_str());
    writer->Write();
    return writer->GetErrorCode() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
  }
  const int result = vtkRegressionTestImage(window);
  if (result == vtkRegressionTester::DO_INTERACTOR || result == vtkRegressionTester::NOT_RUN)
  {
    interactor->Start();
  }
  return result == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}

#endif
