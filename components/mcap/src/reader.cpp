#include <sonoservo/mcap/reader.hpp>

#include <zlib.h>

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "byte_io.hpp"
#include "compression.hpp"

namespace sonoservo::mcap {

using detail::ByteReader;

namespace {

std::uint32_t crcOf(std::uint32_t crc, std::span<const std::uint8_t> bytes) {
  while (!bytes.empty()) {
    const std::size_t n = std::min<std::size_t>(bytes.size(), 1u << 30);
    crc = static_cast<std::uint32_t>(::crc32(crc, bytes.data(), static_cast<uInt>(n)));
    bytes = bytes.subspan(n);
  }
  return crc;
}

std::string hex(std::uint32_t v) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%08x", v);
  return text;
}

class Walker {
 public:
  Walker(const std::string& path, const ReadHandler& handler, const ReaderOptions& options)
      : file_(path, std::ios::binary), handler_(handler), options_(options) {
    if (!file_) throw std::runtime_error("cannot open '" + path + "'");
    file_.seekg(0, std::ios::end);
    size_ = static_cast<std::uint64_t>(file_.tellg());
    file_.seekg(0);
  }

  void run(ReadReport& report) {
    report_ = &report;
    readMagic(0, "opening");
    std::uint64_t pos = kMagic.size();
    dataCrc_ = crcOf(0, kMagic);
    bool first = true;
    while (!done_) {
      const std::uint64_t start = pos;
      if (size_ - pos < 9)
        throw FormatError(pos, size_ == pos
                                   ? "file ends after " + std::to_string(pos) + " bytes without a footer (cut?)"
                                   : "record header cut: " + std::to_string(size_ - pos) + " bytes left");
      std::uint8_t head[9];
      read(pos, head, 9);
      const auto op = static_cast<Opcode>(head[0]);
      std::uint64_t length = 0;
      for (int i = 0; i < 8; ++i) length |= static_cast<std::uint64_t>(head[1 + i]) << (8 * i);
      pos += 9;
      if (length > size_ - pos)
        throw FormatError(start, "record (opcode " + std::to_string(head[0]) + ") claims " + std::to_string(length) +
                                     " bytes, " + std::to_string(size_ - pos) + " left in the file (cut?)");
      if (length > options_.maxRecordBytes)
        throw FormatError(start, "record of " + std::to_string(length) + " bytes exceeds the reader's limit of " +
                                     std::to_string(options_.maxRecordBytes));
      buffer_.resize(static_cast<std::size_t>(length));
      read(pos, buffer_.data(), length);
      pos += length;
      if (first && op != Opcode::Header) throw FormatError(start, "first record is not a Header");
      first = false;
      if (section_ == Section::Data && op != Opcode::DataEnd && op != Opcode::Footer) {
        dataCrc_ = crcOf(dataCrc_, {head, 9});
        dataCrc_ = crcOf(dataCrc_, buffer_);
      }
      if (section_ == Section::Summary && op != Opcode::Footer) {
        summaryCrc_ = crcOf(summaryCrc_, {head, 9});
        summaryCrc_ = crcOf(summaryCrc_, buffer_);
      }
      record(op, start, {head, 9}, ByteReader(buffer_, pos - length));
    }
    if (report.stopped) return;  // the caller asked to stop: the rest of the file is not checked
    readMagic(pos, "closing");
    if (pos + kMagic.size() != size_)
      throw FormatError(pos + kMagic.size(),
                        std::to_string(size_ - pos - kMagic.size()) + " bytes after the closing magic");
    report.complete = true;
  }

 private:
  enum class Section { Data, Summary };

  void read(std::uint64_t at, std::uint8_t* out, std::uint64_t n) {
    file_.seekg(static_cast<std::streamoff>(at));
    file_.read(reinterpret_cast<char*>(out), static_cast<std::streamsize>(n));
    if (static_cast<std::uint64_t>(file_.gcount()) != n) throw FormatError(at, "read error");
  }

  void readMagic(std::uint64_t at, const char* which) {
    std::uint8_t magic[8];
    if (size_ < at + 8) throw FormatError(at, std::string("file too short for the ") + which + " magic");
    read(at, magic, 8);
    if (!std::equal(kMagic.begin(), kMagic.end(), magic))
      throw FormatError(at, std::string("bad ") + which + " magic (not an MCAP v0 file)");
  }

  void record(Opcode op, std::uint64_t start, std::span<const std::uint8_t> head, ByteReader r) {
    switch (op) {
      case Opcode::Header:
        report_->header.profile = r.string("profile");
        report_->header.library = r.string("library");
        if (handler_.onHeader) handler_.onHeader(report_->header);
        return;
      case Opcode::Schema: return schema(r, start);
      case Opcode::Channel: return channel(r, start);
      case Opcode::Message: return message(r, start);
      case Opcode::Chunk: return chunk(r, start);
      case Opcode::DataEnd: return dataEnd(r, start);
      case Opcode::Statistics: report_->statistics = statistics(r); return;
      case Opcode::Footer: return footer(r, start, head);
      default: return;  // indexes, attachments, metadata, unknown opcodes: not needed for a linear read
    }
  }

  void schema(ByteReader& r, std::uint64_t start) {
    Schema s;
    s.id = r.u16("schema.id");
    s.name = r.string("schema.name");
    s.encoding = r.string("schema.encoding");
    const auto data = r.bytes(r.u32("schema.data"), "schema.data");
    s.data.assign(data.begin(), data.end());
    if (s.id == 0) return;  // invalid, ignored (spec)
    if (auto it = schemas_.find(s.id); it != schemas_.end()) {
      if (!(it->second == s)) throw FormatError(start, "schema " + std::to_string(s.id) + " redefined differently");
      return;
    }
    if (section_ == Section::Summary) return;
    schemas_[s.id] = s;
    if (handler_.onSchema) handler_.onSchema(s);
  }

  void channel(ByteReader& r, std::uint64_t start) {
    Channel c;
    c.id = r.u16("channel.id");
    c.schemaId = r.u16("channel.schema_id");
    c.topic = r.string("channel.topic");
    c.messageEncoding = r.string("channel.message_encoding");
    c.metadata = r.stringMap("channel.metadata");
    if (auto it = channels_.find(c.id); it != channels_.end()) {
      if (!(it->second == c)) throw FormatError(start, "channel " + std::to_string(c.id) + " redefined differently");
      return;
    }
    if (section_ == Section::Summary) return;
    if (c.schemaId != 0 && !schemas_.contains(c.schemaId))
      throw FormatError(start, "channel " + std::to_string(c.id) + " refers to schema " + std::to_string(c.schemaId) +
                                   ", not defined before it");
    channels_[c.id] = c;
    if (handler_.onChannel) handler_.onChannel(c);
  }

  void message(ByteReader& r, std::uint64_t start) {
    MessageView m;
    m.channelId = r.u16("message.channel_id");
    m.sequence = r.u32("message.sequence");
    m.logTime = r.u64("message.log_time");
    m.publishTime = r.u64("message.publish_time");
    m.data = r.rest();
    const auto it = channels_.find(m.channelId);
    if (it == channels_.end())
      throw FormatError(start, "message on channel " + std::to_string(m.channelId) + ", not defined before it");
    ++report_->messages;
    if (handler_.onMessage && !handler_.onMessage(m, it->second)) {
      report_->stopped = true;
      done_ = true;
    }
  }

  void chunk(ByteReader& r, std::uint64_t start) {
    r.u64("chunk.message_start_time");
    r.u64("chunk.message_end_time");
    const std::uint64_t uncompressedSize = r.u64("chunk.uncompressed_size");
    const std::uint32_t crc = r.u32("chunk.uncompressed_crc");
    const std::string compression = r.string("chunk.compression");
    const std::uint64_t n = r.u64("chunk.records");
    const auto compressed = r.bytes(n, "chunk.records");
    if (uncompressedSize > options_.maxChunkBytes)
      throw FormatError(start, "chunk claims " + std::to_string(uncompressedSize) +
                                   " uncompressed bytes, over the limit of " + std::to_string(options_.maxChunkBytes));
    const auto records = detail::decompress(compression, compressed, uncompressedSize, start);
    if (options_.validateCrcs && crc != 0 && crcOf(0, records) != crc)
      throw FormatError(start, "chunk CRC " + hex(crcOf(0, records)) + " does not match its record's " + hex(crc));
    ++report_->chunks;
    const std::span<const std::uint8_t> all(records);
    std::size_t pos = 0;
    while (pos < records.size() && !done_) {
      ByteReader head(all.subspan(pos), start);
      if (head.remaining() < 9) throw FormatError(start, "record cut at byte " + std::to_string(pos) + " of the chunk");
      const auto op = static_cast<Opcode>(head.u8("opcode"));
      const std::uint64_t length = head.u64("length");
      if (length > head.remaining())
        throw FormatError(start, "record at byte " + std::to_string(pos) + " of the chunk claims " +
                                     std::to_string(length) + " bytes, " + std::to_string(head.remaining()) + " left");
      ByteReader body(all.subspan(pos + 9, static_cast<std::size_t>(length)), start);
      if (op == Opcode::Schema)
        schema(body, start);
      else if (op == Opcode::Channel)
        channel(body, start);
      else if (op == Opcode::Message)
        message(body, start);
      else if (static_cast<std::uint8_t>(op) < 0x80)
        throw FormatError(start, "record of opcode " + std::to_string(static_cast<int>(op)) + " inside a chunk");
      pos += 9 + static_cast<std::size_t>(length);
    }
  }

  void dataEnd(ByteReader& r, std::uint64_t start) {
    const std::uint32_t crc = r.u32("data_end.data_section_crc");
    if (options_.validateCrcs && crc != 0 && crc != dataCrc_)
      throw FormatError(start, "data section CRC " + hex(dataCrc_) + " does not match Data End's " + hex(crc));
    section_ = Section::Summary;
    summaryCrc_ = 0;
  }

  static Statistics statistics(ByteReader& r) {
    Statistics s;
    s.messageCount = r.u64("statistics.message_count");
    s.schemaCount = r.u16("statistics.schema_count");
    s.channelCount = r.u32("statistics.channel_count");
    s.attachmentCount = r.u32("statistics.attachment_count");
    s.metadataCount = r.u32("statistics.metadata_count");
    s.chunkCount = r.u32("statistics.chunk_count");
    s.messageStartTime = r.u64("statistics.message_start_time");
    s.messageEndTime = r.u64("statistics.message_end_time");
    const std::uint32_t n = r.u32("statistics.channel_message_counts");
    const std::uint64_t start = r.offset();
    ByteReader counts(r.bytes(n, "statistics.channel_message_counts"), start);
    while (counts.remaining() > 0) {
      const auto id = counts.u16("channel id");
      s.channelMessageCounts[id] = counts.u64("count");
    }
    return s;
  }

  void footer(ByteReader& r, std::uint64_t start, std::span<const std::uint8_t> head) {
    const std::uint64_t summaryStart = r.u64("footer.summary_start");
    const std::uint64_t summaryOffsetStart = r.u64("footer.summary_offset_start");
    const std::uint32_t crc = r.u32("footer.summary_crc");
    if (section_ == Section::Summary && options_.validateCrcs && crc != 0) {
      std::uint32_t expected = crcOf(summaryCrc_, head);
      std::uint8_t fields[16];
      for (int i = 0; i < 8; ++i) {
        fields[i] = static_cast<std::uint8_t>(summaryStart >> (8 * i));
        fields[8 + i] = static_cast<std::uint8_t>(summaryOffsetStart >> (8 * i));
      }
      expected = crcOf(expected, fields);
      if (expected != crc)
        throw FormatError(start, "summary CRC " + hex(expected) + " does not match the footer's " + hex(crc));
    }
    report_->hasSummary = summaryStart != 0;
    done_ = true;
  }

  std::ifstream file_;
  const ReadHandler& handler_;
  const ReaderOptions& options_;
  ReadReport* report_ = nullptr;
  std::uint64_t size_ = 0;
  std::vector<std::uint8_t> buffer_;
  std::map<std::uint16_t, Schema> schemas_;
  std::map<std::uint16_t, Channel> channels_;
  Section section_ = Section::Data;
  std::uint32_t dataCrc_ = 0, summaryCrc_ = 0;
  bool done_ = false;
};

}  // namespace

ReadReport readMcap(const std::string& path, const ReadHandler& handler, const ReaderOptions& options) {
  ReadReport report;
  Walker walker(path, handler, options);
  try {
    walker.run(report);
  } catch (const FormatError& e) {
    report.error = e;
  }
  return report;
}

}  // namespace sonoservo::mcap
