// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// The command line of a detailmap subcommand: positional arguments and options with their
// values, parsed and checked the same way by every subcommand.
#ifndef DetailMapArguments_h
#define DetailMapArguments_h

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace detailmap
{
// The default --height-scale of height2normal and displace: heights as they are in the map.
constexpr double DefaultHeightScale = 1.0;

// Command-line arguments: positional ones, and options with their values. Every
// malformed argument throws a Failure with BadCommandLineStatus.
class Arguments
{
public:
  // `valued` maps each option to how many values it takes; flags take none. --help and -h
  // set Help; any other word starting with "--" must be in `valued`.
  Arguments(int argc, char* argv[], const std::map<std::string, int>& valued);

  bool Has(const std::string& option) const;

  // The option's index-th value, or `fallback` when the option is absent.
  std::string String(const std::string& option, const std::string& fallback, int index = 0) const;
  double Number(const std::string& option, double fallback, int index = 0) const;
  int Integer(const std::string& option, int fallback, int index = 0) const;

  // Number(), which must lie in [low, high]: "OPTION is LOW to HIGH, not VALUE" otherwise.
  // Number() itself refuses NaN and infinities.
  double NumberInRange(
    const std::string& option, double fallback, double low, double high, int index = 0) const;

  // Integer(), which must lie in [low, high]: "OPTION is LOW to HIGH" otherwise.
  int IntegerInRange(const std::string& option, int fallback, int low, int high) const;

  // Throws "MESSAGE (see --help)" unless there are exactly `count` positional arguments.
  void RequirePositional(std::size_t count, const std::string& message) const;

  bool Help = false;
  std::vector<std::string> Positional;
  std::map<std::string, std::vector<std::string>> Options;
};

// The value `choices` maps `value` to; "OPTION is one of A, B, not "VALUE"" otherwise.
int Choice(
  const std::string& option, const std::string& value, const std::map<std::string, int>& choices);

// A "MESSAGE (see --help)" failure with BadCommandLineStatus.
[[noreturn]] void ThrowUsage(const std::string& message);
}

#endif
