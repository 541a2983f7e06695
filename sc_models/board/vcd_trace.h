// `--vcd FILE`: a VCD trace file that exists only when asked for. Without a path nothing is
// created and every model's trace() is simply never called, so tracing costs nothing when off.
#pragma once

#include <string>

#include <systemc>

namespace bdda::sc {

class VcdTrace {
 public:
  // path: the VCD file to write (written exactly there); empty: tracing off.
  explicit VcdTrace(std::string path);
  ~VcdTrace();
  VcdTrace(const VcdTrace&) = delete;
  VcdTrace& operator=(const VcdTrace&) = delete;

  sc_core::sc_trace_file* file() const { return file_; }
  explicit operator bool() const { return file_ != nullptr; }
  // Closes the file now (also done by the destructor); file() is null afterwards.
  void close();

 private:
  std::string path_;
  sc_core::sc_trace_file* file_ = nullptr;
};

}  // namespace bdda::sc
