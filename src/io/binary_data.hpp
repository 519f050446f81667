// Binary values in a chosen byte order, for the readers and writers of the
// binary formats (VTK legacy BINARY is big-endian, VTU and MSH say theirs).
// Binary_out collects values in a large buffer and hands it to the stream in
// 1 MiB pieces, so that writing a mesh costs a memcpy per value, not a
// formatted write.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <memory>
#include <ostream>
#include <string_view>
#include <type_traits>

namespace hexcomb::io::detail {

// The unsigned integer of the same size as T, for swapping T's bytes.
template <class T>
using Bits = std::conditional_t<sizeof(T) == 1, std::uint8_t,
                                std::conditional_t<sizeof(T) == 2, std::uint16_t,
                                                   std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>>>;

template <class U>
constexpr U byteswap(U x) {
  U y = 0;
  for (std::size_t i = 0; i < sizeof(U); ++i) y = static_cast<U>((y << 8) | ((x >> (8 * i)) & 0xff));
  return y;
}

// The T stored in sizeof(T) bytes at p in byte order `order`.
template <class T>
T from_bytes(const char* p, std::endian order) {
  Bits<T> raw;
  std::memcpy(&raw, p, sizeof raw);
  if (order != std::endian::native) raw = byteswap(raw);
  T value;
  std::memcpy(&value, &raw, sizeof value);
  return value;
}

class Binary_out {
 public:
  Binary_out(std::ostream& out, std::endian order) : out_(out), order_(order), buffer_(new char[capacity]) {}
  Binary_out(const Binary_out&) = delete;
  Binary_out& operator=(const Binary_out&) = delete;
  ~Binary_out() { flush(); }

  template <class T>
  void put(T value) {
    static_assert(std::is_arithmetic_v<T>);
    Bits<T> raw;
    std::memcpy(&raw, &value, sizeof raw);
    if (order_ != std::endian::native) raw = byteswap(raw);
    if (size_ + sizeof raw > capacity) flush();
    std::memcpy(buffer_.get() + size_, &raw, sizeof raw);
    size_ += sizeof raw;
  }
  // Text between the binary blocks (keywords, XML), as it is.
  void text(std::string_view s) {
    if (size_ + s.size() > capacity) flush();
    if (s.size() > capacity) {
      out_.write(s.data(), static_cast<std::streamsize>(s.size()));
      return;
    }
    std::memcpy(buffer_.get() + size_, s.data(), s.size());
    size_ += s.size();
  }
  void flush() {
    out_.write(buffer_.get(), static_cast<std::streamsize>(size_));
    size_ = 0;
  }

 private:
  static constexpr std::size_t capacity = std::size_t{1} << 20;
  std::ostream& out_;
  std::endian order_;
  std::unique_ptr<char[]> buffer_;
  std::size_t size_ = 0;
};

}  // namespace hexcomb::io::detail
