#include "bdda/rtl/fst_output.h"

#include <cstdint>
#include <fstream>
#include <vector>

#include "bdda/io/output_file.h"

namespace bdda::rtl {

FstOutput::FstOutput(const std::string& path) {
  if (path.empty()) return;
  file_ = std::make_unique<io::OutputFile>(path);
  writer_path_ = file_->temp_path();
}

FstOutput::~FstOutput() = default;

void FstOutput::commit() {
  if (!file_) return;
  // The FST writer does not report a failed write (fstapi.c checks no fwrite): a cut file is
  // found here.
  if (!fst_complete(file_->temp_path()))
    throw io::OutputError(
        file_->path(),
        "the FST writer left an incomplete file (its blocks do not add up to a whole "
        "FST file; the disk may be full)");
  file_->commit_external();
}

namespace {
uint64_t big_endian64(const unsigned char* p) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | p[i];
  return v;
}
}  // namespace

bool fst_complete(const std::string& path) {
  // Walks the file's blocks (gtkwave's fstapi.c, which Verilator bundles): each is one type byte
  // and a big-endian 64-bit length that counts itself and the payload. The bundled reader is not
  // used: on a cut file fstReaderOpen() loops for ever. A whole file is blocks end to end, a
  // header first, no block still tagged FST_BL_SKIP (255: "being written"), a geometry and a
  // hierarchy block (written at close), and as many value change blocks as the header (rewritten
  // at close) counts.
  enum : unsigned {
    kHeader = 0,
    kVcData = 1,
    kGeometry = 3,
    kHier = 4,
    kHierLz4 = 6,
    kHierLz4Duo = 7,
    kVcDynAlias = 5,
    kVcDynAlias2 = 8,
    kLastKnown = 8
  };
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  const std::vector<unsigned char> f((std::istreambuf_iterator<char>(in)),
                                     std::istreambuf_iterator<char>());
  constexpr std::size_t kVcCountAt = 1 + 8 + 7 * 8;  // header: 7 words before vc_section_count
  if (f.size() < kVcCountAt + 8 || f[0] != kHeader) return false;
  uint64_t vc_blocks = 0;
  bool geometry = false, hierarchy = false;
  std::size_t pos = 0;
  while (pos < f.size()) {
    if (f.size() - pos < 9) return false;
    const unsigned type = f[pos];
    const uint64_t length = big_endian64(&f[pos + 1]);
    if (type > kLastKnown || length < 8 || length > f.size() - pos - 1) return false;
    if (type == kVcData || type == kVcDynAlias || type == kVcDynAlias2) ++vc_blocks;
    geometry |= type == kGeometry;
    hierarchy |= type == kHier || type == kHierLz4 || type == kHierLz4Duo;
    pos += 1 + static_cast<std::size_t>(length);
  }
  return geometry && hierarchy && vc_blocks > 0 && vc_blocks == big_endian64(&f[kVcCountAt]);
}

}  // namespace bdda::rtl
