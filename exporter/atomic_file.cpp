// exporter/atomic_file.cpp — write-to-temporary-then-rename.
#include "exporter/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <locale>
#include <system_error>

namespace rf::exporter {
namespace {

// `os << double` as the default facet writes it (printf's %.{precision}g), through std::to_chars, which gives the
// same text several times faster: the tables' numbers were a quarter of a small run's instructions (callgrind).
// Anything but the plain general format (a width, fixed or scientific, showpos ...) and non-finite values go to
// the default facet.
class DoubleNumPut : public std::num_put<char> {
 protected:
  iter_type do_put(iter_type out, std::ios_base& str, char fill, double v) const override {
    constexpr std::ios_base::fmtflags kOther =
        std::ios_base::floatfield | std::ios_base::showpos | std::ios_base::showpoint | std::ios_base::uppercase;
    const std::streamsize precision = str.precision();
    if (str.width() != 0 || (str.flags() & kOther) || !std::isfinite(v) || precision <= 0 || precision > 40)
      return std::num_put<char>::do_put(out, str, fill, v);
    char buf[64];
    const std::to_chars_result r =
        std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, static_cast<int>(precision));
    for (const char* c = buf; c != r.ptr; ++c) *out++ = *c;
    return out;
  }
};

// The stream's locale with DoubleNumPut, when its numbers are the C locale's (a '.' and no digit grouping).
std::locale with_fast_doubles(const std::locale& base) {
  const auto& punct = std::use_facet<std::numpunct<char>>(base);
  if (punct.decimal_point() != '.' || !punct.grouping().empty()) return base;
  return std::locale(base, new DoubleNumPut);
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path path) : path_(std::move(path)) {
  tmp_ = path_;
  tmp_ += ".tmp." + std::to_string(::getpid());
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw OutputError("cannot write '" + path_.string() + "': " + std::strerror(errno));
  out_.imbue(with_fast_doubles(out_.getloc()));
  out_.precision(17);
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }
}

void AtomicFile::commit() {
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok) throw OutputError("cannot write '" + path_.string() + "': write failed (disk full?)");
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) throw OutputError("cannot write '" + path_.string() + "': " + ec.message());
  committed_ = true;
}

void write_file_atomically(const std::filesystem::path& path, const std::string& content) {
  AtomicFile f(path);
  f.stream() << content;
  f.commit();
}

void ensure_directory(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw OutputError("cannot create output folder '" + dir.string() + "': " +
                      (ec ? ec.message() : std::string("a file with that name exists")));
  if (::access(dir.c_str(), W_OK) != 0)
    throw OutputError("output folder '" + dir.string() + "' is not writable: " + std::strerror(errno));
}

}  // namespace rf::exporter
