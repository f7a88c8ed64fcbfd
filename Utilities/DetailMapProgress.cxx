// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
#include "DetailMapProgress.h"

#include "DetailMapFailure.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"

#include <cstdio>
#include <unistd.h>

namespace detailmap
{
namespace
{
// The bar's length: one '#' for every 3 to 4 percent, and the whole line within 100
// columns for the longest task name.
constexpr int BarWidth = 30;
// The least width of the step name and of the estimate: a line redrawn with "\r" over a
// longer one blanks what the longer one left, for the usual step names and estimates.
constexpr int StepColumn = 24;
constexpr int EstimateColumn = 18;
// No estimate before 1% is done: until then the pace is mostly start-up time.
constexpr double EstimateFrom = 0.01;
// Plain lines (not on a terminal) come once per tenth, so a log gets at most 11 per step.
constexpr int LinesPerStep = 10;
// So that a fraction such as 0.3, computed as 0.29999..., counts as its tenth.
constexpr double TenthSlack = 1e-9;

// The nearest whole number to the non-negative x.
int Rounded(double x)
{
  return static_cast<int>(x + 0.5);
}

const std::string ErrorHeader = "ERROR:";
const std::string WarningHeader = "Warning:";
const std::string ClassPrefixEnd = "): ";

bool StartsWith(const std::string& text, const std::string& start)
{
  return text.compare(0, start.size(), start) == 0;
}
}

std::string MessageText(const char* message)
{
  std::string text = message ? message : "";
  const size_t newline = text.find('\n');
  if (StartsWith(text, ErrorHeader) || StartsWith(text, WarningHeader))
  {
    text = newline == std::string::npos ? text : text.substr(newline + 1);
  }
  const size_t prefix = text.find(ClassPrefixEnd);
  if (StartsWith(text, "vtk") && prefix != std::string::npos)
  {
    text = text.substr(prefix + ClassPrefixEnd.size());
  }
  for (char& c : text)
  {
    c = c == '\n' ? ' ' : c;
  }
  while (!text.empty() && (text.back() == ' ' || text.back() == '.'))
  {
    text.pop_back();
  }
  return text;
}

Watch::Watch(const std::string& task)
  : Task(task)
  , Terminal(isatty(fileno(stderr)) != 0)
{
  this->Timer->StartTimer();
}

Watch::~Watch()
{
  if (this->Terminal && this->Shown)
  {
    std::fprintf(stderr, "\n");
  }
}

void Watch::On(vtkAlgorithm* algorithm)
{
  vtkNew<vtkCallbackCommand> progress, error, warning;
  progress->SetCallback(&Watch::Progress);
  error->SetCallback(&Watch::Error);
  warning->SetCallback(&Watch::Warning);
  for (vtkCallbackCommand* command : { progress.Get(), error.Get(), warning.Get() })
  {
    command->SetClientData(this);
  }
  algorithm->AddObserver(vtkCommand::ProgressEvent, progress);
  algorithm->AddObserver(vtkCommand::ErrorEvent, error);
  algorithm->AddObserver(vtkCommand::WarningEvent, warning);
}

void Watch::OnMessages(vtkObject* object)
{
  vtkNew<vtkCallbackCommand> error, warning;
  error->SetCallback(&Watch::Error);
  warning->SetCallback(&Watch::Warning);
  error->SetClientData(this);
  warning->SetClientData(this);
  object->AddObserver(vtkCommand::ErrorEvent, error);
  object->AddObserver(vtkCommand::WarningEvent, warning);
}

void Watch::Check()
{
  if (!this->FirstError.empty())
  {
    throw Failure(this->FirstError);
  }
}

void Watch::Update(vtkAlgorithm* algorithm)
{
  algorithm->Update();
  this->Check();
}

void Watch::Progress(vtkObject* caller, unsigned long, void* clientData, void* callData)
{
  auto* self = static_cast<Watch*>(clientData);
  const double done = *static_cast<double*>(callData);
  const std::string step = static_cast<vtkAlgorithm*>(caller)->GetClassName();
  self->Timer->StopTimer();
  const double elapsed = self->Timer->GetElapsedTime();
  self->StartStepIfNew(step, elapsed);
  if (self->Terminal)
  {
    self->ShowBar(step, done, elapsed);
  }
  else
  {
    self->ShowLine(step, done, elapsed);
  }
}

void Watch::StartStepIfNew(const std::string& step, double elapsed)
{
  if (step != this->LastStep)
  {
    this->LastStep = step;
    this->StepStart = elapsed;
    this->LastTenth = -1;
  }
}

void Watch::ShowBar(const std::string& step, double done, double elapsed)
{
  // The estimate is for the step in progress, from its own pace so far.
  const double spent = elapsed - this->StepStart;
  const double left = done > EstimateFrom ? spent * (1.0 - done) / done : -1.0;
  const int filled = Rounded(done * BarWidth);
  const std::string estimate =
    left >= 0.0 ? "about " + std::to_string(Rounded(left)) + " s left" : "";
  std::fprintf(stderr, "\r%s: %-*s [%-*s] %3d%%  %-*s", this->Task.c_str(), StepColumn,
    step.c_str(), BarWidth, std::string(filled, '#').c_str(), Rounded(100 * done), EstimateColumn,
    estimate.c_str());
  std::fflush(stderr);
  this->Shown = true;
}

void Watch::ShowLine(const std::string& step, double done, double elapsed)
{
  const int tenth = static_cast<int>(done * LinesPerStep + TenthSlack);
  if (tenth > this->LastTenth)
  {
    std::fprintf(stderr, "%s: %s %d%% (%.1f s)\n", this->Task.c_str(), step.c_str(),
      (100 / LinesPerStep) * tenth, elapsed);
    this->LastTenth = tenth;
  }
}

void Watch::Error(vtkObject*, unsigned long, void* clientData, void* callData)
{
  auto* self = static_cast<Watch*>(clientData);
  if (self->FirstError.empty())
  {
    self->FirstError = MessageText(static_cast<const char*>(callData));
  }
}

void Watch::Warning(vtkObject*, unsigned long, void* clientData, void* callData)
{
  auto* self = static_cast<Watch*>(clientData);
  std::fprintf(stderr, "%swarning: %s\n", self->Terminal && self->Shown ? "\n" : "",
    MessageText(static_cast<const char*>(callData)).c_str());
}
}
