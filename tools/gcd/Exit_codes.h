// The exit codes of `gcd`, documented in its --help and in the README, and the error that
// carries one up to main().

#ifndef GCD_TOOL_EXIT_CODES_H
#define GCD_TOOL_EXIT_CODES_H

#include <stdexcept>
#include <string>

namespace gcd_tool {

enum Exit_code : int {
  exit_ok = 0,              // done
  exit_bad_input = 1,       // a file cannot be read, or the library refuses the mesh or a parameter
  exit_usage = 2,           // the command line is wrong
  exit_cannot_write = 3,    // an output cannot be written
  exit_internal_error = 4,  // anything else: a bug to report
  exit_interrupted = 5,     // stopped by SIGINT or SIGTERM
  exit_some_failed = 6      // `gcd batch`: some meshes failed (the manifest says why)
};

// An error the user can act on, with the exit code it ends the program with.
class Tool_error : public std::runtime_error
{
public:
  Tool_error(Exit_code code, const std::string& message) : std::runtime_error(message), code_(code) {}
  Exit_code code() const { return code_; }

private:
  Exit_code code_;
};

}  // namespace gcd_tool

#endif  // GCD_TOOL_EXIT_CODES_H
