// Outputs written whole or not at all: to a temporary file in the same folder, renamed
// into place, so that a reader (a user, `gcd batch` started again) never sees half a file;
// and the folders they go to.

#ifndef GCD_TOOL_ATOMIC_FILE_H
#define GCD_TOOL_ATOMIC_FILE_H

#include <string>

namespace gcd_tool {

// a temporary name in the folder of `path` that ends as `path` does, since CGAL's writers
// take the format from the extension
std::string temporary_file_name(const std::string& path);

// renames `temporary` to `path`; throws Tool_error(exit_cannot_write), with `temporary` removed
void move_into_place(const std::string& temporary, const std::string& path);

// writes `text` to `path` through a temporary file; throws Tool_error(exit_cannot_write)
void write_file_atomically(const std::string& path, const std::string& text);

// makes the folder `path` and the folders above it, if needed; throws
// Tool_error(exit_cannot_write)
void make_folders(const std::string& path);

}  // namespace gcd_tool

#endif  // GCD_TOOL_ATOMIC_FILE_H
