#include "core/checkpoint.h"

#include <sstream>

namespace apibrm {

void ArchiveWriter::put(const Matrix& m) {
  put(static_cast<std::int64_t>(m.rows()));
  put(static_cast<std::int64_t>(m.cols()));
  bytes_.append(reinterpret_cast<const char*>(m.data()), sizeof(double) * static_cast<std::size_t>(m.size()));
}

void ArchiveWriter::put(const Vector& v) {
  put(static_cast<std::int64_t>(v.size()));
  bytes_.append(reinterpret_cast<const char*>(v.data()), sizeof(double) * static_cast<std::size_t>(v.size()));
}

void ArchiveWriter::put(const Rng& rng) {
  std::ostringstream s;
  s << rng;  // the standard's text form of the engine's whole state
  put(s.str());
}

std::string ArchiveReader::get_string() {
  const std::uint64_t n = get<std::uint64_t>();
  if (n > remaining()) fail();
  return std::string(take(static_cast<std::size_t>(n)), static_cast<std::size_t>(n));
}

Matrix ArchiveReader::get_matrix() {
  const auto rows = get<std::int64_t>(), cols = get<std::int64_t>();
  if (rows < 0 || cols < 0 || (cols > 0 && static_cast<std::uint64_t>(rows) > remaining() / sizeof(double) / static_cast<std::uint64_t>(cols))) fail();
  Matrix m(rows, cols);
  if (m.size() > 0) std::memcpy(m.data(), take(sizeof(double) * static_cast<std::size_t>(m.size())), sizeof(double) * static_cast<std::size_t>(m.size()));
  return m;
}

Vector ArchiveReader::get_vector_xd() {
  const auto n = get<std::int64_t>();
  if (n < 0 || static_cast<std::uint64_t>(n) > remaining() / sizeof(double)) fail();
  Vector v(n);
  if (n > 0) std::memcpy(v.data(), take(sizeof(double) * static_cast<std::size_t>(n)), sizeof(double) * static_cast<std::size_t>(n));
  return v;
}

void ArchiveReader::get(Rng& rng) {
  std::istringstream s(get_string());
  s >> rng;
  if (!s) fail();
}

void ArchiveReader::finish() const {
  if (!done()) throw InputError(where_ + ": " + std::to_string(remaining()) + " bytes left over (a checkpoint of another apibrm?)");
}

const char* ArchiveReader::take(std::size_t n) {
  if (n > remaining()) fail();
  const char* p = bytes_.data() + at_;
  at_ += n;
  return p;
}

void ArchiveReader::fail() const { throw InputError(where_ + ": truncated or damaged checkpoint"); }

}  // namespace apibrm
