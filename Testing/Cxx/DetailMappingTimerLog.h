// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// The events of vtkTimerLog whose names start with a prefix (for TestTangentFrames and
// BenchTangentFrames, which read vtkTangentFrames' stages).
#ifndef DetailMappingTimerLog_h
#define DetailMappingTimerLog_h

#include "vtkTimerLog.h"

#include <string>
#include <vector>

namespace dmtest
{
struct TimerEvent
{
  std::string Name; // without the prefix
  vtkTimerLogEntry::LogEntryType Type;
  double WallTime;
};

// The logged events named `prefix` + something, in the log's order.
inline std::vector<TimerEvent> TimerLogEvents(const std::string& prefix)
{
  std::vector<TimerEvent> events;
  for (int e = 0; e < vtkTimerLog::GetNumberOfEvents(); ++e)
  {
    const std::string name = vtkTimerLog::GetEventString(e);
    if (name.compare(0, prefix.size(), prefix) == 0)
    {
      events.push_back({ name.substr(prefix.size()), vtkTimerLog::GetEventType(e),
        vtkTimerLog::GetEventWallTime(e) });
    }
  }
  return events;
}
}

#endif
