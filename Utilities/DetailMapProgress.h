// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Progress reporting for detailmap: every algorithm a subcommand runs is watched by one
// Watch, which prints its progress to stderr (a bar with a time estimate on a terminal,
// plain lines otherwise), prints its warnings, and keeps its first error.
#ifndef DetailMapProgress_h
#define DetailMapProgress_h

#include "vtkNew.h"
#include "vtkTimerLog.h"

#include <string>

class vtkAlgorithm;
class vtkObject;

namespace detailmap
{
// The text of a VTK error or warning without its "ERROR: In <file>, line <n>" header
// and the "vtkClass (0x...): " prefix, on one line.
std::string MessageText(const char* message);

// Watches algorithms: prints their progress, keeps their first error, prints their warnings.
class Watch
{
public:
  // `task` (the subcommand's name) starts every progress line.
  Watch(const std::string& task);
  // Ends the progress bar's line.
  ~Watch();

  Watch(const Watch&) = delete;
  Watch& operator=(const Watch&) = delete;

  // Observes the algorithm's progress, error and warning events.
  void On(vtkAlgorithm* algorithm);

  // Observes the error and warning events of an object that is not an algorithm.
  void OnMessages(vtkObject* object);

  // Throws the first error seen, if any.
  void Check();

  // Updates the algorithm, then Check().
  void Update(vtkAlgorithm* algorithm);

private:
  static void Progress(vtkObject* caller, unsigned long, void* clientData, void* callData);
  static void Error(vtkObject*, unsigned long, void* clientData, void* callData);
  static void Warning(vtkObject*, unsigned long, void* clientData, void* callData);

  // Restarts the step clock when `step` is not the step last reported.
  void StartStepIfNew(const std::string& step, double elapsed);
  // The terminal's bar for `done` (0 to 1) of `step`, redrawn in place.
  void ShowBar(const std::string& step, double done, double elapsed);
  // A plain line for `done` of `step`, once per tenth.
  void ShowLine(const std::string& step, double done, double elapsed);

  std::string Task;
  bool Terminal;
  bool Shown = false;
  int LastTenth = -1;
  std::string LastStep;
  double StepStart = 0.0;
  std::string FirstError;
  vtkNew<vtkTimerLog> Timer;
};
}

#endif
