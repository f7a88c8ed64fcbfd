// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// detailmap's one way to fail: a one-line message and an exit status.
#ifndef DetailMapFailure_h
#define DetailMapFailure_h

#include <stdexcept>
#include <string>

namespace detailmap
{
// Exit statuses: bad input (a missing or unreadable file, a filter's error) and a bad
// command line (an unknown option, a missing argument, a value out of range).
constexpr int BadInputStatus = 1;
constexpr int BadCommandLineStatus = 2;

// A failure to report in one line, with exit status Status.
struct Failure : std::runtime_error
{
  Failure(const std::string& what, int status = BadInputStatus)
    : std::runtime_error(what)
    , Status(status)
  {
  }
  int Status;
};
}

#endif
