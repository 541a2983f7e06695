#include "board/vcd_trace.h"

#include <cstdio>
#include <utility>

namespace bdda::sc {

namespace {
const std::string kSuffix = ".vcd";  // sc_create_vcd_trace_file() always appends it

bool ends_with_suffix(const std::string& s) {
  return s.size() >= kSuffix.size() &&
         s.compare(s.size() - kSuffix.size(), kSuffix.size(), kSuffix) == 0;
}
}  // namespace

VcdTrace::VcdTrace(std::string path) : path_(std::move(path)) {
  if (path_.empty()) return;
  const std::string stem =
      ends_with_suffix(path_) ? path_.substr(0, path_.size() - kSuffix.size()) : path_;
  file_ = sc_core::sc_create_vcd_trace_file(stem.c_str());
  file_->set_time_unit(1, sc_core::SC_NS);
}

void VcdTrace::close() {
  if (file_ == nullptr) return;
  sc_core::sc_close_vcd_trace_file(file_);
  file_ = nullptr;
  if (!ends_with_suffix(path_)) std::rename((path_ + kSuffix).c_str(), path_.c_str());
}

VcdTrace::~VcdTrace() {
  close();
}

}  // namespace bdda::sc
