// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Helpers shared by the DetailMapping C++ tests.
#ifndef DetailMappingTestUtilities_h
#define DetailMappingTestUtilities_h

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkObject.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtksys/SystemTools.hxx"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace dmtest
{
// Counts the ErrorEvents and WarningEvents of the objects it observes, and keeps their text.
class MessageCatcher : public vtkCommand
{
public:
  static MessageCatcher* New() { return new MessageCatcher; }

  void Execute(vtkObject*, unsigned long event, void* callData) override
  {
    const std::string text = callData ? static_cast<const char*>(callData) : "";
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings).push_back(text);
  }

  // Observe errors and warnings of `object` (and of its executive, for pipeline errors).
  void Watch(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this);
    object->AddObserver(vtkCommand::WarningEvent, this);
  }

  void Clear()
  {
    this->Errors.clear();
    this->Warnings.clear();
  }

  // True when some error mentioned every one of `needles`.
  bool ErrorMentions(const std::vector<std::string>& needles) const
  {
    return Mentions(this->Errors, needles);
  }
  bool WarningMentions(const std::vector<std::string>& needles) const
  {
    return Mentions(this->Warnings, needles);
  }

  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;

private:
  static bool Mentions(
    const std::vector<std::string>& messages, const std::vector<std::string>& needles)
  {
    for (const auto& message : messages)
    {
      bool all = true;
      for (const auto& needle : needles)
      {
        all = all && message.find(needle) != std::string::npos;
      }
      if (all)
      {
        return true;
      }
    }
    return false;
  }
};

// The value following `flag` on the command line ("" if absent).
inline std::string Argument(int argc, char* argv[], const std::string& flag)
{
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (flag == argv[i])
    {
      return argv[i + 1];
    }
  }
  return std::string();
}

// The test's own folder `name` in the temporary directory given with -T (made if need be).
inline std::string TemporaryDirectory(int argc, char* argv[], const std::string& name)
{
  const std::string folder = Argument(argc, argv, "-T") + "/" + name;
  vtksys::SystemTools::MakeDirectory(folder);
  return folder;
}

// A W x H single-component image of `type` whose texel (i, j) holds value(i, j).
inline vtkSmartPointer<vtkImageData> MakeImage(
  int w, int h, int type, const std::function<double(int, int)>& value)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(w, h, 1);
  image->AllocateScalars(type, 1);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      scalars->SetComponent(static_cast<vtkIdType>(j) * w + i, 0, value(i, j));
    }
  }
  return image;
}

// Tuple i of a 3-component array.
// The largest difference, over the texels of `part` (an image of a sub-extent of `whole`),
// between the point array `name` (the scalars if null) of `part` and of `whole`; -1 where
// either lacks the array or `part` reaches outside `whole`.
inline double LargestPieceDifference(vtkImageData* whole, vtkImageData* part, const char* name)
{
  vtkDataArray* a =
    name ? whole->GetPointData()->GetArray(name) : whole->GetPointData()->GetScalars();
  vtkDataArray* b = name ? part->GetPointData()->GetArray(name) : part->GetPointData()->GetScalars();
  const int* extent = part->GetExtent();
  const int* outer = whole->GetExtent();
  if (!a || !b || a->GetNumberOfComponents() != b->GetNumberOfComponents() ||
    extent[0] < outer[0] || extent[1] > outer[1] || extent[2] < outer[2] || extent[3] > outer[3] ||
    extent[4] < outer[4] || extent[5] > outer[5])
  {
    return -1.0;
  }
  double worst = 0.0;
  for (int k = extent[4]; k <= extent[5]; ++k)
  {
    for (int j = extent[2]; j <= extent[3]; ++j)
    {
      for (int i = extent[0]; i <= extent[1]; ++i)
      {
        int ijk[3] = { i, j, k };
        const vtkIdType t = whole->ComputePointId(ijk);
        const vtkIdType u = part->ComputePointId(ijk);
        for (int c = 0; c < a->GetNumberOfComponents(); ++c)
        {
          worst = std::max(worst, std::abs(a->GetComponent(t, c) - b->GetComponent(u, c)));
        }
      }
    }
  }
  return worst;
}

inline glm::dvec3 Tuple3(vtkDataArray* array, vtkIdType i)
{
  double t[3];
  array->GetTuple(i, t);
  return glm::dvec3(t[0], t[1], t[2]);
}

// Records failed checks; a test returns Result() (EXIT_SUCCESS when none failed).
class Checker
{
public:
  bool operator()(bool condition, const std::string& what)
  {
    if (!condition)
    {
      ++this->Failures;
      std::cerr << "FAILED: " << what << std::endl;
    }
    ++this->Checks;
    return condition;
  }
  int Result() const
  {
    std::cout << this->Checks - this->Failures << " of " << this->Checks << " checks passed"
              << std::endl;
    return this->Failures == 0 && this->Checks > 0 ? EXIT_SUCCESS : EXIT_FAILURE;
  }

private:
  int Checks = 0;
  int Failures = 0;
};

// Checks that `messages` caught no warning or error, and prints what it caught.
inline void CheckNoMessages(Checker& check, const MessageCatcher& messages)
{
  check(messages.Warnings.empty() && messages.Errors.empty(), "no warnings or errors");
  for (const auto& text : messages.Warnings)
  {
    std::cerr << "warning: " << text << "\n";
  }
  for (const auto& text : messages.Errors)
  {
    std::cerr << "error: " << text << "\n";
  }
}
}

#endif
