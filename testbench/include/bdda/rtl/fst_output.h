// FST waves written by Verilator's FST writer through bdda::io::OutputFile: the writer fills a
// temporary beside the destination, which is renamed onto it only when it is a whole FST file.
//
//   FstOutput fst(path);             // empty path: no waves (writer_path() is empty too)
//   open_the_writer(fst.writer_path());
//   ... close the writer ...
//   fst.commit();                    // throws io::OutputError: cut or unreadable FST, full disk
#pragma once

#include <memory>
#include <string>

namespace bdda::io {
class OutputFile;
}

namespace bdda::rtl {

class FstOutput {
 public:
  explicit FstOutput(const std::string& path);
  ~FstOutput();  // not committed: the temporary is removed
  FstOutput(const FstOutput&) = delete;
  FstOutput& operator=(const FstOutput&) = delete;

  const std::string& writer_path() const { return writer_path_; }
  void commit();

 private:
  std::unique_ptr<io::OutputFile> file_;
  std::string writer_path_;
};

// The file is a whole FST file (the block layout of gtkwave/fstapi.c, bundled by Verilator): its
// blocks end to end, header, value change blocks, geometry and hierarchy. A cut file is not.
bool fst_complete(const std::string& path);

}  // namespace bdda::rtl
