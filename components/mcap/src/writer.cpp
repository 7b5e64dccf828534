#include <sonoservo/mcap/writer.hpp>

#include <zlib.h>

#include <iostream>

#include "byte_io.hpp"
#include "compression.hpp"
#include "file_sink.hpp"

namespace sonoservo::mcap {

using detail::ByteWriter;

void WriterOptions::validate() const {
  if (chunkSize < 1024 || chunkSize > (std::size_t{1} << 30))
    throw std::invalid_argument("MCAP chunk size " + std::to_string(chunkSize) + " B outside [1 KiB, 1 GiB]");
}

namespace {

std::uint32_t crcUpdate(std::uint32_t crc, std::span<const std::uint8_t> bytes) {
  // zlib's crc32 takes uInt lengths: feed large buffers in pieces.
  while (!bytes.empty()) {
    const std::size_t n = std::min<std::size_t>(bytes.size(), 1u << 30);
    crc = static_cast<std::uint32_t>(::crc32(crc, bytes.data(), static_cast<uInt>(n)));
    bytes = bytes.subspan(n);
  }
  return crc;
}

}  // namespace

// Named (not anonymous): Writer::State holds them, and a unity build would warn about a type with
// internal linkage inside a class with external linkage (-Wsubobject-linkage).
namespace detail {

struct ChunkIndex {
  std::uint64_t startTime = 0, endTime = 0, offset = 0, length = 0;
  std::map<std::uint16_t, std::uint64_t> messageIndexOffsets;
  std::uint64_t messageIndexLength = 0, compressedSize = 0, uncompressedSize = 0;
};

/// What a chunk adds to the file's statistics and summary; merged once the chunk is on disk.
struct Tally {
  std::uint64_t messages = 0, startTime = 0, endTime = 0;
  std::map<std::uint16_t, std::uint64_t> perChannel;
  std::vector<Schema> schemas;
  std::vector<Channel> channels;
  void addTime(std::uint64_t t) {
    if (messages == 0 || t < startTime) startTime = t;
    if (messages == 0 || t > endTime) endTime = t;
  }
  void merge(Tally&& chunk) {
    if (chunk.messages > 0) {
      startTime = messages == 0 ? chunk.startTime : std::min(startTime, chunk.startTime);
      endTime = messages == 0 ? chunk.endTime : std::max(endTime, chunk.endTime);
    }
    messages += chunk.messages;
    for (const auto& [id, n] : chunk.perChannel) perChannel[id] += n;
    for (auto& s : chunk.schemas) schemas.push_back(std::move(s));
    for (auto& c : chunk.channels) channels.push_back(std::move(c));
  }
};

}  // namespace detail

namespace {

void encodeSchema(ByteWriter& w, const Schema& s) {
  const auto at = w.beginRecord(Opcode::Schema);
  w.u16(s.id);
  w.string(s.name);
  w.string(s.encoding);
  w.u32(static_cast<std::uint32_t>(s.data.size()));
  w.bytes(s.data);
  w.endRecord(at);
}

void encodeChannel(ByteWriter& w, const Channel& c) {
  const auto at = w.beginRecord(Opcode::Channel);
  w.u16(c.id);
  w.u16(c.schemaId);
  w.string(c.topic);
  w.string(c.messageEncoding);
  w.stringMap(c.metadata);
  w.endRecord(at);
}

}  // namespace

struct Writer::State {
  State(const std::string& path, WriterOptions o) : options(std::move(o)), sink(path) {}

  WriterOptions options;
  detail::FileSink sink;
  bool open = true;
  std::uint32_t dataCrc = 0;  // CRC of every byte from the magic to the end of the last record written
  std::uint64_t committedSize = 0;
  std::uint32_t committedCrc = 0;
  std::uint16_t nextSchemaId = 1, nextChannelId = 0;
  std::map<std::uint16_t, Channel> channels;  // every channel added (for write's check)
  std::vector<std::uint8_t> chunk;            // uncompressed records of the open chunk
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunkIndex;
  detail::Tally pending;    // the open chunk
  detail::Tally committed;  // chunks on disk
  std::vector<detail::ChunkIndex> chunkIndexes;

  void append(std::span<const std::uint8_t> bytes) {
    sink.append(bytes);
    dataCrc = crcUpdate(dataCrc, bytes);
  }
  void commit() {
    committedSize = sink.size();
    committedCrc = dataCrc;
  }

  void start() {
    std::vector<std::uint8_t> bytes(kMagic.begin(), kMagic.end());
    ByteWriter w(bytes);
    const auto at = w.beginRecord(Opcode::Header);
    w.string(options.profile);
    w.string(options.library);
    w.endRecord(at);
    append(bytes);
    commit();
  }

  void flushChunk() {
    if (chunk.empty()) return;
    const auto compressed = detail::compress(options.compression, chunk, options.compressionLevel);
    std::vector<std::uint8_t> bytes;
    bytes.reserve(compressed.size() + 128);
    ByteWriter w(bytes);
    detail::ChunkIndex index;
    index.startTime = pending.messages ? pending.startTime : 0;
    index.endTime = pending.messages ? pending.endTime : 0;
    index.offset = sink.size();
    index.compressedSize = compressed.size();
    index.uncompressedSize = chunk.size();
    const auto at = w.beginRecord(Opcode::Chunk);
    w.u64(index.startTime);
    w.u64(index.endTime);
    w.u64(chunk.size());
    w.u32(crcUpdate(0, chunk));
    w.string(compressionName(options.compression));
    w.u64(compressed.size());
    w.bytes(compressed);
    w.endRecord(at);
    index.length = bytes.size();
    for (const auto& [channel, entries] : chunkIndex) {
      index.messageIndexOffsets[channel] = index.offset + bytes.size();
      const auto indexAt = w.beginRecord(Opcode::MessageIndex);
      w.u16(channel);
      w.u32(static_cast<std::uint32_t>(entries.size() * 16));
      for (const auto& [time, offset] : entries) {
        w.u64(time);
        w.u64(offset);
      }
      w.endRecord(indexAt);
    }
    index.messageIndexLength = bytes.size() - index.length;
    append(bytes);  // throws on a full disk: the chunk is not committed
    chunkIndexes.push_back(std::move(index));
    committed.merge(std::move(pending));
    pending = detail::Tally{};
    chunk.clear();
    chunkIndex.clear();
    commit();
  }

  std::vector<std::uint8_t> summary() const {
    std::vector<std::uint8_t> bytes;
    ByteWriter w(bytes);
    const std::uint64_t start = sink.size();
    struct Group {
      Opcode op;
      std::uint64_t start, length;
    };
    std::vector<Group> groups;
    auto group = [&](Opcode op, auto&& body) {
      const std::uint64_t begin = bytes.size();
      body();
      if (bytes.size() > begin) groups.push_back({op, start + begin, bytes.size() - begin});
    };
    group(Opcode::Schema, [&] {
      for (const auto& s : committed.schemas) encodeSchema(w, s);
    });
    group(Opcode::Channel, [&] {
      for (const auto& c : committed.channels) encodeChannel(w, c);
    });
    group(Opcode::Statistics, [&] {
      const auto at = w.beginRecord(Opcode::Statistics);
      w.u64(committed.messages);
      w.u16(static_cast<std::uint16_t>(committed.schemas.size()));
      w.u32(static_cast<std::uint32_t>(committed.channels.size()));
      w.u32(0);  // attachments
      w.u32(0);  // metadata
      w.u32(static_cast<std::uint32_t>(chunkIndexes.size()));
      w.u64(committed.messages ? committed.startTime : 0);
      w.u64(committed.messages ? committed.endTime : 0);
      const auto mapAt = w.reserveLength32();
      for (const auto& [id, n] : committed.perChannel) {
        w.u16(id);
        w.u64(n);
      }
      w.patchLength32(mapAt);
      w.endRecord(at);
    });
    group(Opcode::ChunkIndex, [&] {
      for (const auto& c : chunkIndexes) {
        const auto at = w.beginRecord(Opcode::ChunkIndex);
        w.u64(c.startTime);
        w.u64(c.endTime);
        w.u64(c.offset);
        w.u64(c.length);
        const auto mapAt = w.reserveLength32();
        for (const auto& [id, offset] : c.messageIndexOffsets) {
          w.u16(id);
          w.u64(offset);
        }
        w.patchLength32(mapAt);
        w.u64(c.messageIndexLength);
        w.string(compressionName(options.compression));
        w.u64(c.compressedSize);
        w.u64(c.uncompressedSize);
        w.endRecord(at);
      }
    });
    const std::uint64_t summaryOffsetStart = start + bytes.size();
    for (const auto& g : groups) {
      const auto at = w.beginRecord(Opcode::SummaryOffset);
      w.u8(static_cast<std::uint8_t>(g.op));
      w.u64(g.start);
      w.u64(g.length);
      w.endRecord(at);
    }
    w.u8(static_cast<std::uint8_t>(Opcode::Footer));
    w.u64(8 + 8 + 4);  // the footer's length is known now: the CRC below covers it
    w.u64(start);
    w.u64(summaryOffsetStart);
    w.u32(crcUpdate(0, bytes));  // summary start .. footer's summary_offset_start
    w.bytes(kMagic);
    return bytes;
  }

  void finish() {
    std::vector<std::uint8_t> end;
    ByteWriter w(end);
    const auto at = w.beginRecord(Opcode::DataEnd);
    w.u32(dataCrc);
    w.endRecord(at);
    sink.append(end);
    sink.append(summary());
    sink.close();
    open = false;
  }

  /// After a refused write: back to the last complete chunk, then try to close the file there.
  [[noreturn]] void failAndSalvage(const WriteError& cause) {
    open = false;
    std::string outcome;
    try {
      sink.truncate(committedSize);
      dataCrc = committedCrc;
      pending = detail::Tally{};
      chunk.clear();
      chunkIndex.clear();
      finish();
      outcome = "the file was closed after its last complete chunk (" + std::to_string(committed.messages) +
                " messages, valid MCAP)";
    } catch (const WriteError&) {
      try {
        sink.truncate(committedSize);
      } catch (const WriteError&) {
      }
      outcome = "the file ends after its last complete chunk (" + std::to_string(committed.messages) +
                " messages) without a footer: no room even for the summary";
    }
    throw WriteError(std::string(cause.what()) + "; recording stopped: " + outcome);
  }
};

Writer::Writer(const std::string& path, WriterOptions options) {
  options.validate();
  state_ = std::make_unique<State>(path, std::move(options));
  state_->start();  // nothing to salvage before the header: the error goes to the caller
}

Writer::~Writer() {
  try {
    close();
  } catch (const std::exception& e) {
    std::cerr << "mcap: " << e.what() << "\n";
  }
}

std::uint16_t Writer::addSchema(const std::string& name, const std::string& encoding,
                                std::span<const std::uint8_t> data) {
  if (!state_->open) throw WriteError("MCAP writer is closed");
  Schema s{state_->nextSchemaId++, name, encoding, {data.begin(), data.end()}};
  ByteWriter w(state_->chunk);
  encodeSchema(w, s);
  state_->pending.schemas.push_back(std::move(s));
  return state_->pending.schemas.back().id;
}

std::uint16_t Writer::addChannel(std::uint16_t schemaId, const std::string& topic, const std::string& messageEncoding,
                                 const std::map<std::string, std::string>& metadata) {
  if (!state_->open) throw WriteError("MCAP writer is closed");
  if (schemaId >= state_->nextSchemaId)
    throw std::invalid_argument("MCAP: unknown schema id " + std::to_string(schemaId));
  Channel c{state_->nextChannelId++, schemaId, topic, messageEncoding, metadata};
  ByteWriter w(state_->chunk);
  encodeChannel(w, c);
  state_->channels[c.id] = c;
  state_->pending.channels.push_back(std::move(c));
  return state_->pending.channels.back().id;
}

void Writer::write(std::uint16_t channelId, std::uint32_t sequence, std::uint64_t logTime, std::uint64_t publishTime,
                   std::span<const std::uint8_t> data) {
  auto& s = *state_;
  if (!s.open) throw WriteError("MCAP writer is closed");
  if (!s.channels.contains(channelId))
    throw std::invalid_argument("MCAP: unknown channel id " + std::to_string(channelId));
  s.chunkIndex[channelId].emplace_back(logTime, s.chunk.size());
  ByteWriter w(s.chunk);
  const auto at = w.beginRecord(Opcode::Message);
  w.u16(channelId);
  w.u32(sequence);
  w.u64(logTime);
  w.u64(publishTime);
  w.bytes(data);
  w.endRecord(at);
  s.pending.addTime(logTime);
  ++s.pending.messages;
  ++s.pending.perChannel[channelId];
  if (s.chunk.size() >= s.options.chunkSize) {
    try {
      s.flushChunk();
    } catch (const WriteError& e) {
      s.failAndSalvage(e);
    }
  }
}

void Writer::close() {
  auto& s = *state_;
  if (!s.open) return;
  try {
    s.flushChunk();
    s.finish();
  } catch (const WriteError& e) {
    s.failAndSalvage(e);
  }
}

WriterStats Writer::stats() const {
  return {state_->committed.messages + state_->pending.messages, state_->chunkIndexes.size(), state_->sink.size()};
}

bool Writer::isOpen() const { return state_->open; }

}  // namespace sonoservo::mcap
