#include "symremesh/pipeline/atomic_file.h"

#include "symremesh/core/errors.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

namespace fs = std::filesystem;

namespace symremesh {
namespace {

fs::path folderOf(const fs::path& path) {
  const fs::path parent = path.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

}  // namespace

void checkOutputPath(const std::string& path, bool overwrite) {
  if (path.empty()) throw OutputError("output path is empty");
  const fs::path p(path);
  const fs::path folder = folderOf(p);
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) {
    throw OutputError(path + ": output folder " + folder.string() + " does not exist");
  }
  if (::access(folder.c_str(), W_OK) != 0) {
    throw OutputError(path + ": output folder " + folder.string() + " is not writable");
  }
  if (fs::is_directory(p, ec)) throw OutputError(path + ": is a directory");
  if (fs::exists(p, ec) && !overwrite) {
    throw OutputError(path + ": exists (use --force to overwrite)");
  }
}

void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const fs::path target(path);
  const fs::path folder = folderOf(target);
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) {
    throw OutputError(path + ": output folder " + folder.string() + " does not exist");
  }
  std::random_device rd;
  const fs::path tmp =
      folder / ("." + target.filename().string() + ".tmp-" + std::to_string(rd()) +
                std::to_string(::getpid()));
  try {
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) throw OutputError(path + ": cannot create a file in " + folder.string());
      write(out);
      out.flush();
      if (!out) throw OutputError(path + ": write failed (" + std::strerror(errno) + ")");
    }
    fs::rename(tmp, target, ec);
    if (ec) throw OutputError(path + ": cannot rename the temporary file (" + ec.message() + ")");
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
}

void writeTextFileAtomically(const std::string& path, const std::string& text) {
  writeFileAtomically(path, [&text](std::ostream& out) { out << text; });
}

}  // namespace symremesh
