// Little-endian serialization helpers shared by the MCAP writer and reader (internal).
#pragma once

#include <cstdint>
#include <cstring>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace rovercosim::logger::detail {

/// Appends MCAP primitives (little-endian integers, length-prefixed strings) to a buffer.
class ByteWriter {
 public:
  explicit ByteWriter(std::vector<std::uint8_t>& out) : out_(out) {}
  void u8(std::uint8_t v) { out_.push_back(v); }
  void u16(std::uint16_t v) { le(v, 2); }
  void u32(std::uint32_t v) { le(v, 4); }
  void u64(std::uint64_t v) { le(v, 8); }
  void raw(const void* p, std::size_t n) {
    if (n == 0) return;
    // resize + memcpy rather than insert(): GCC 12 emits a false -Wstringop-overflow for the
    // latter on a vector that is empty at the call site.
    const std::size_t old = out_.size();
    out_.resize(old + n);
    std::memcpy(out_.data() + old, p, n);
  }
  void str(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    raw(s.data(), s.size());
  }
  void strMap(const std::map<std::string, std::string>& m) {
    std::uint64_t len = 0;
    for (const auto& [k, v] : m) len += 8 + k.size() + v.size();
    u32(static_cast<std::uint32_t>(len));
    for (const auto& [k, v] : m) {
      str(k);
      str(v);
    }
  }
  void u16u64Map(const std::map<std::uint16_t, std::uint64_t>& m) {
    u32(static_cast<std::uint32_t>(m.size() * 10));
    for (const auto& [k, v] : m) {
      u16(k);
      u64(v);
    }
  }
  /// Writes opcode and a placeholder length; returns the position to patch with endRecord.
  std::size_t beginRecord(std::uint8_t opcode) {
    u8(opcode);
    const std::size_t at = out_.size();
    u64(0);
    return at;
  }
  void endRecord(std::size_t at) {
    const std::uint64_t len = out_.size() - at - 8;
    for (int i = 0; i < 8; ++i) out_[at + i] = static_cast<std::uint8_t>(len >> (8 * i));
  }
  std::size_t size() const { return out_.size(); }

 private:
  // One resize for the n bytes, not n push_backs: the recorder writes ~30 bytes of integers
  // per message.
  void le(std::uint64_t v, int n) {
    std::uint8_t b[8];
    for (int i = 0; i < n; ++i) b[i] = static_cast<std::uint8_t>(v >> (8 * i));
    raw(b, static_cast<std::size_t>(n));
  }
  std::vector<std::uint8_t>& out_;
};

/// Bounds-checked cursor over a record body; every getter returns false when bytes run out.
class ByteReader {
 public:
  explicit ByteReader(std::span<const std::uint8_t> b) : b_(b) {}
  bool u8(std::uint8_t& v) { return le(v, 1); }
  bool u16(std::uint16_t& v) { return le(v, 2); }
  bool u32(std::uint32_t& v) { return le(v, 4); }
  bool u64(std::uint64_t& v) { return le(v, 8); }
  bool bytes(std::uint64_t n, std::span<const std::uint8_t>& out) {
    if (n > remaining()) return false;
    out = b_.subspan(pos_, n);
    pos_ += n;
    return true;
  }
  bool str(std::string& s) {
    std::uint32_t n = 0;
    std::span<const std::uint8_t> d;
    if (!u32(n) || !bytes(n, d)) return false;
    s.assign(reinterpret_cast<const char*>(d.data()), d.size());
    return true;
  }
  bool strMap(std::map<std::string, std::string>& m) {
    std::uint32_t n = 0;
    std::span<const std::uint8_t> d;
    if (!u32(n) || !bytes(n, d)) return false;
    ByteReader r(d);
    while (r.remaining() > 0) {
      std::string k, v;
      if (!r.str(k) || !r.str(v)) return false;
      m[k] = v;
    }
    return true;
  }
  bool u16u64Map(std::map<std::uint16_t, std::uint64_t>& m) {
    std::uint32_t n = 0;
    std::span<const std::uint8_t> d;
    if (!u32(n) || !bytes(n, d) || n % 10 != 0) return false;
    ByteReader r(d);
    while (r.remaining() > 0) {
      std::uint16_t k = 0;
      std::uint64_t v = 0;
      if (!r.u16(k) || !r.u64(v)) return false;
      m[k] = v;
    }
    return true;
  }
  std::uint64_t remaining() const { return b_.size() - pos_; }
  std::uint64_t position() const { return pos_; }

 private:
  template <typename T>
  bool le(T& v, int n) {
    if (remaining() < static_cast<std::uint64_t>(n)) return false;
    std::uint64_t x = 0;
    for (int i = 0; i < n; ++i) x |= static_cast<std::uint64_t>(b_[pos_ + i]) << (8 * i);
    v = static_cast<T>(x);
    pos_ += n;
    return true;
  }
  std::span<const std::uint8_t> b_;
  std::uint64_t pos_ = 0;
};

}  // namespace rovercosim::logger::detail
