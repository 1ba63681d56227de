#include "Atomic_file.h"

#include "Exit_codes.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace gcd_tool {

std::string temporary_file_name(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  const std::string folder = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  return folder + ".partial-" + std::to_string(getpid()) + "-" + name;
}

void move_into_place(const std::string& temporary, const std::string& path)
{
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw Tool_error(exit_cannot_write, "cannot write " + path);
  }
}

void write_file_atomically(const std::string& path, const std::string& text)
{
  const std::string temporary = temporary_file_name(path);
  {
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    out.close();
    if (!out) {
      std::remove(temporary.c_str());
      throw Tool_error(exit_cannot_write, "cannot write " + path);
    }
  }
  move_into_place(temporary, path);
}

void make_folders(const std::string& path)
{
  std::error_code error;
  std::filesystem::create_directories(path, error);
  if (error) throw Tool_error(exit_cannot_write, "cannot create " + path + ": " + error.message());
}

}  // namespace gcd_tool
