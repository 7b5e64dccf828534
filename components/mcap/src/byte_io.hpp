#pragma once
// Little-endian serialisation of the MCAP field types (spec "Serialization"): integers, String,
// length-prefixed Bytes, Map<string,string>. ByteReader checks every length against what is left
// before it reads or allocates, and throws FormatError with the absolute file offset.
#include <sonoservo/mcap/records.hpp>

#include <cstring>
#include <string>
#include <vector>

namespace sonoservo::mcap::detail {

class ByteWriter {
 public:
  explicit ByteWriter(std::vector<std::uint8_t>& out) : out_(out) {}
  template <class T>
  void integer(T value) {
    for (std::size_t i = 0; i < sizeof(T); ++i) out_.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
  }
  void u8(std::uint8_t v) { out_.push_back(v); }
  void u16(std::uint16_t v) { integer(v); }
  void u32(std::uint32_t v) { integer(v); }
  void u64(std::uint64_t v) { integer(v); }
  void bytes(std::span<const std::uint8_t> data) { out_.insert(out_.end(), data.begin(), data.end()); }
  void string(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    out_.insert(out_.end(), s.begin(), s.end());
  }
  void stringMap(const std::map<std::string, std::string>& map) {
    const std::size_t lengthAt = reserveLength32();
    for (const auto& [key, value] : map) {
      string(key);
      string(value);
    }
    patchLength32(lengthAt);
  }
  /// Writes a placeholder uint32 length; patchLength32 fills in the bytes written after it.
  std::size_t reserveLength32() {
    const std::size_t at = out_.size();
    u32(0);
    return at;
  }
  void patchLength32(std::size_t at) {
    const auto length = static_cast<std::uint32_t>(out_.size() - at - 4);
    for (int i = 0; i < 4; ++i) out_[at + i] = static_cast<std::uint8_t>(length >> (8 * i));
  }
  /// Starts a record: opcode and a placeholder uint64 length; endRecord fills the length in.
  std::size_t beginRecord(Opcode op) {
    u8(static_cast<std::uint8_t>(op));
    const std::size_t at = out_.size();
    u64(0);
    return at;
  }
  void endRecord(std::size_t at) {
    const auto length = static_cast<std::uint64_t>(out_.size() - at - 8);
    for (int i = 0; i < 8; ++i) out_[at + i] = static_cast<std::uint8_t>(length >> (8 * i));
  }

 private:
  std::vector<std::uint8_t>& out_;
};

class ByteReader {
 public:
  /// `data` starts at file offset `base` (for error messages).
  ByteReader(std::span<const std::uint8_t> data, std::uint64_t base) : data_(data), base_(base) {}
  std::size_t remaining() const { return data_.size() - pos_; }
  std::uint64_t offset() const { return base_ + pos_; }
  template <class T>
  T integer(const char* field) {
    need(sizeof(T), field);
    T value = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) value |= static_cast<T>(static_cast<T>(data_[pos_ + i]) << (8 * i));
    pos_ += sizeof(T);
    return value;
  }
  std::uint8_t u8(const char* f) { return integer<std::uint8_t>(f); }
  std::uint16_t u16(const char* f) { return integer<std::uint16_t>(f); }
  std::uint32_t u32(const char* f) { return integer<std::uint32_t>(f); }
  std::uint64_t u64(const char* f) { return integer<std::uint64_t>(f); }
  std::span<const std::uint8_t> bytes(std::uint64_t n, const char* field) {
    need(n, field);
    auto view = data_.subspan(pos_, static_cast<std::size_t>(n));
    pos_ += static_cast<std::size_t>(n);
    return view;
  }
  std::span<const std::uint8_t> rest() { return bytes(remaining(), "data"); }
  std::string string(const char* field) {
    const auto n = u32(field);
    const auto view = bytes(n, field);
    return std::string(view.begin(), view.end());
  }
  std::map<std::string, std::string> stringMap(const char* field) {
    const auto n = u32(field);
    const std::uint64_t start = offset();  // before bytes() moves past the map
    ByteReader inner(bytes(n, field), start);
    std::map<std::string, std::string> map;
    while (inner.remaining() > 0) {
      std::string key = inner.string(field);
      map[std::move(key)] = inner.string(field);
    }
    return map;
  }
  [[noreturn]] void fail(const std::string& what) const { throw FormatError(offset(), what); }

 private:
  void need(std::uint64_t n, const char* field) const {
    if (n > remaining())
      fail(std::string("field '") + field + "' needs " + std::to_string(n) + " bytes, " + std::to_string(remaining()) +
           " left in the record");
  }
  std::span<const std::uint8_t> data_;
  std::uint64_t base_;
  std::size_t pos_ = 0;
};

}  // namespace sonoservo::mcap::detail
