// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// The main of a fuzz target built without libFuzzer: runs LLVMFuzzerTestOneInput once on
// every file named on the command line and on every file in the folders named there (in
// name order), so that ctest replays the committed corpus with any compiler.
//   Fuzz<Target> <file or folder>...
#include "FuzzCommon.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <vector>

namespace fs = std::filesystem;

int main(int argc, char* argv[])
{
  std::vector<fs::path> files;
  for (int a = 1; a < argc; ++a)
  {
    const fs::path path(argv[a]);
    if (fs::is_directory(path))
    {
      for (const auto& entry : fs::directory_iterator(path))
      {
        if (entry.is_regular_file())
        {
          files.push_back(entry.path());
        }
      }
    }
    else if (fs::is_regular_file(path))
    {
      files.push_back(path);
    }
    else
    {
      std::cerr << "No such file or folder: " << path << "\n";
      return 1;
    }
  }
  std::sort(files.begin(), files.end());
  if (files.empty())
  {
    std::cerr << "No inputs to replay.\n";
    return 1;
  }
  for (const fs::path& file : files)
  {
    std::ifstream in(file, std::ios::binary);
    const std::vector<char> bytes(
      (std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::cout << "replaying " << file.filename().string() << " (" << bytes.size() << " bytes)"
              << std::endl;
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
  }
  std::cout << files.size() << " input(s) replayed without a crash\n";
  return 0;
}
