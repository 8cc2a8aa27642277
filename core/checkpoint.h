// The binary archive of a checkpoint (docs/REFERENCE.md, "Checkpoints"): the exact bits of a
// learner's state, so that a run resumed from it computes what the uninterrupted run computes.
// Values are written in the machine's byte order (a checkpoint resumes on the same kind of
// machine); every read checks that the archive holds enough bytes and throws InputError naming the
// archive otherwise.
//   requires: a reader reads in the order and with the types the writer wrote; the reader's bytes
//             outlive it (it keeps a reference).
//   ensures:  what is read is bit for bit what was put (matrices with their shape and storage);
//             a short archive, a length beyond the bytes left or unread bytes at finish() is an
//             InputError naming `where`, never a read past the end.
#pragma once

#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "core/error.h"
#include "core/types.h"

namespace apibrm {

class ArchiveWriter {
 public:
  template <class T>
    requires std::is_trivially_copyable_v<T>
  void put(const T& v) {
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void put(const std::string& s) {
    put(static_cast<std::uint64_t>(s.size()));
    bytes_.append(s);
  }
  template <class T>
    requires std::is_trivially_copyable_v<T>
  void put(const std::vector<T>& v) {
    put(static_cast<std::uint64_t>(v.size()));
    bytes_.append(reinterpret_cast<const char*>(v.data()), sizeof(T) * v.size());
  }
  // The whole storage, spare capacity included, so that a restored matrix has the shape and
  // strides of the saved one (Eigen's kernels choose their paths by them).
  void put(const Matrix& m);
  void put(const Vector& v);
  void put(const Rng& rng);
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class ArchiveReader {
 public:
  ArchiveReader(const std::string& bytes, std::string where) : bytes_(bytes), where_(std::move(where)) {}
  template <class T>
    requires std::is_trivially_copyable_v<T>
  T get() {
    T v;
    std::memcpy(&v, take(sizeof v), sizeof v);
    return v;
  }
  std::string get_string();
  template <class T>
    requires std::is_trivially_copyable_v<T>
  std::vector<T> get_vector() {
    const std::uint64_t n = get<std::uint64_t>();
    if (n > remaining() / std::max<std::size_t>(1, sizeof(T))) fail();
    std::vector<T> v(static_cast<std::size_t>(n));
    if (n > 0) std::memcpy(v.data(), take(sizeof(T) * v.size()), sizeof(T) * v.size());
    return v;
  }
  Matrix get_matrix();
  Vector get_vector_xd();
  void get(Rng& rng);
  bool done() const { return at_ == bytes_.size(); }
  // InputError unless every byte was read (the archive is of this build's format).
  void finish() const;

 private:
  const char* take(std::size_t n);
  std::size_t remaining() const { return bytes_.size() - at_; }
  [[noreturn]] void fail() const;
  const std::string& bytes_;
  std::string where_;
  std::size_t at_ = 0;
};

}  // namespace apibrm
