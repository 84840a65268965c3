#pragma once
/// ROS 2's wire encoding of a message (docs/ros.md, "Encoding"): plain CDR, little-endian, as the
/// rmw layers write into bags. A 4-byte encapsulation header (00 01 00 00) comes first; every
/// primitive is aligned to its size, counted from the end of that header; a string is its u32
/// length with the terminating NUL, its bytes and the NUL; a sequence is its u32 element count
/// and its elements; a fixed array is its elements only.

#include <bit>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

namespace cmcl::ros {

static_assert(std::endian::native == std::endian::little, "the CDR coder copies little-endian bytes as they are");

/// Bytes that are not a CDR message of the expected type; what() says where and why.
class CdrError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CdrWriter {
 public:
  CdrWriter() : bytes_("\x00\x01\x00\x00", 4) {}

  template <class T>
  requires std::is_arithmetic_v<T>
  void put(T value) {
    align(sizeof(T));
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  void put_string(std::string_view text);
  /// A sequence's element count; its elements follow.
  void put_count(std::size_t count) { put(static_cast<std::uint32_t>(count)); }
  /// `count` primitives, aligned once (a fixed array, or a sequence's elements after put_count).
  template <class T>
  requires std::is_arithmetic_v<T>
  void put_array(const T* values, std::size_t count) {
    if (count == 0) return;
    align(sizeof(T));
    bytes_.append(reinterpret_cast<const char*>(values), count * sizeof(T));
  }
  std::string take() { return std::move(bytes_); }

 private:
  void align(std::size_t size) { bytes_.resize(4 + (bytes_.size() - 4 + size - 1) / size * size, '\0'); }
  std::string bytes_;
};

class CdrReader {
 public:
  /// Checks the encapsulation header: CDR, little-endian. Throws CdrError.
  explicit CdrReader(std::string_view bytes);

  template <class T>
  requires std::is_arithmetic_v<T> T get() {
    T value;
    get_array(&value, 1);
    return value;
  }
  std::string get_string();
  /// A sequence's element count, checked against what is left: each element takes at least
  /// `min_element_bytes`.
  std::size_t get_count(std::size_t min_element_bytes);
  template <class T>
  requires std::is_arithmetic_v<T>
  void get_array(T* out, std::size_t count) {
    if (count == 0) return;
    align(sizeof(T));
    need(count * sizeof(T));
    std::memcpy(out, bytes_.data() + offset_, count * sizeof(T));
    offset_ += count * sizeof(T);
  }
  /// Bytes not read yet (a message may end in up to 3 bytes of padding).
  std::size_t left() const { return bytes_.size() - offset_; }

 private:
  void align(std::size_t size);
  void need(std::size_t n) const;
  std::string_view bytes_;
  std::size_t offset_ = 4;
};

}  // namespace cmcl::ros
