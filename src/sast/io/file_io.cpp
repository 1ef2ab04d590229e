// SPDX-License-Identifier: BSD-3-Clause
#include "sast/io/file_io.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "sast/core/error.h"

namespace sast {

namespace fs = std::filesystem;

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path + ": cannot write file");
    out << text;
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw InputError(path + ": write failed");
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw InputError(path + ": cannot write file: " + ec.message());
  }
}

}  // namespace sast
