// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
#include "DetailMapArguments.h"

#include "DetailMapFailure.h"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace detailmap
{
namespace
{
bool IsHelp(const std::string& arg)
{
  return arg == "--help" || arg == "-h";
}

bool IsOption(const std::string& arg)
{
  return arg.compare(0, 2, "--") == 0;
}
}

Arguments::Arguments(int argc, char* argv[], const std::map<std::string, int>& valued)
{
  for (int i = 0; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (IsHelp(arg))
    {
      this->Help = true;
    }
    else if (IsOption(arg))
    {
      auto option = valued.find(arg);
      if (option == valued.end())
      {
        throw Failure("unknown option " + arg, BadCommandLineStatus);
      }
      std::vector<std::string> values;
      for (int v = 0; v < option->second; ++v)
      {
        if (++i >= argc)
        {
          throw Failure(
            arg + " needs " + std::to_string(option->second) + " value(s)", BadCommandLineStatus);
        }
        values.emplace_back(argv[i]);
      }
      this->Options[arg] = values;
    }
    else
    {
      this->Positional.push_back(arg);
    }
  }
}

bool Arguments::Has(const std::string& option) const
{
  return this->Options.count(option) > 0;
}

std::string Arguments::String(
  const std::string& option, const std::string& fallback, int index) const
{
  auto found = this->Options.find(option);
  return found == this->Options.end() ? fallback : found->second[index];
}

double Arguments::Number(const std::string& option, double fallback, int index) const
{
  const std::string text = this->String(option, "", index);
  if (text.empty())
  {
    return fallback;
  }
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (!end || *end != '\0')
  {
    throw Failure(option + " takes a number, not \"" + text + "\"", BadCommandLineStatus);
  }
  if (!std::isfinite(value))
  {
    throw Failure(option + " takes a finite number, not \"" + text + "\"", BadCommandLineStatus);
  }
  return value;
}

double Arguments::NumberInRange(
  const std::string& option, double fallback, double low, double high, int index) const
{
  const double value = this->Number(option, fallback, index);
  if (!(value >= low && value <= high))
  {
    std::ostringstream range;
    range << option << " is " << low << " to " << high << ", not " << value;
    throw Failure(range.str(), BadCommandLineStatus);
  }
  return value;
}

int Arguments::Integer(const std::string& option, int fallback, int index) const
{
  const double value = this->Number(option, fallback, index);
  if (!(std::abs(value) <= std::numeric_limits<int>::max()) || value != static_cast<int>(value))
  {
    throw Failure(option + " takes a whole number", BadCommandLineStatus);
  }
  return static_cast<int>(value);
}

int Arguments::IntegerInRange(const std::string& option, int fallback, int low, int high) const
{
  const int value = this->Integer(option, fallback);
  if (value < low || value > high)
  {
    throw Failure(
      option + " is " + std::to_string(low) + " to " + std::to_string(high), BadCommandLineStatus);
  }
  return value;
}

void Arguments::RequirePositional(std::size_t count, const std::string& message) const
{
  if (this->Positional.size() != count)
  {
    ThrowUsage(message);
  }
}

int Choice(
  const std::string& option, const std::string& value, const std::map<std::string, int>& choices)
{
  auto found = choices.find(value);
  if (found == choices.end())
  {
    std::string known;
    for (const auto& choice : choices)
    {
      known += (known.empty() ? "" : ", ") + choice.first;
    }
    throw Failure(option + " is one of " + known + ", not \"" + value + "\"", BadCommandLineStatus);
  }
  return found->second;
}

void ThrowUsage(const std::string& message)
{
  throw Failure(message + " (see --help)", BadCommandLineStatus);
}
}
