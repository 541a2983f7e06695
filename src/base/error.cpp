#include "bdda/error.h"

#include <string>
#include <utility>

namespace bdda {

namespace {
std::string format_location(const std::string& file, int line, int column,
                            const std::string& cause) {
  std::string out = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    out += ":" + std::to_string(line);
    if (column > 0) out += ":" + std::to_string(column);
  }
  return out + ": error: " + cause;
}
}  // namespace

InputError::InputError(std::string file, int line, int column, std::string cause)
    : std::runtime_error(format_location(file, line, column, cause)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      cause_(std::move(cause)) {}

}  // namespace bdda
