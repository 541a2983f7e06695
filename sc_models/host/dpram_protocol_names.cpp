// Names of the DPRAM protocol's status and error codes (for reports and test messages).
#include "dpram_protocol.h"

namespace bdda::dpram {

const char* to_string(Status s) {
  switch (s) {
    case Status::boot:
      return "boot";
    case Status::ready:
      return "ready";
    case Status::filling:
      return "filling";
    case Status::moving:
      return "moving";
    case Status::done:
      return "done";
    case Status::error:
      return "error";
  }
  return "unknown status";
}

const char* to_string(Error e) {
  switch (e) {
    case Error::none:
      return "none";
    case Error::block_oversize:
      return "block oversize";
    case Error::block_stream:
      return "malformed block stream";
    case Error::sample_overflow:
      return "sample ring overflow";
    case Error::underrun:
      return "underrun";
    case Error::feed_budget:
      return "feed above budget";
    case Error::param:
      return "bad parameter";
    case Error::command:
      return "bad command";
    case Error::aborted:
      return "aborted";
    case Error::stack_overflow:
      return "DSP stack overflow";
  }
  return "unknown error";
}

}  // namespace bdda::dpram
