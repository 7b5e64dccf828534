// The MCAP writer and reader (components/mcap): round trips, every CRC, damage reported at its offset
// with the intact messages before it delivered, bounded sizes, and a full disk (RLIMIT_FSIZE).
#include <sonoservo/mcap/reader.hpp>
#include <sonoservo/mcap/writer.hpp>

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>

namespace sonoservo::mcap {
namespace {

namespace fs = std::filesystem;

fs::path tempFile(const std::string& name) {
  return fs::temp_directory_path() / ("sonoservo_mcap_" + name + "_" + std::to_string(getpid()) + ".mcap");
}

std::vector<std::uint8_t> payload(std::uint32_t index, std::size_t size) {
  std::vector<std::uint8_t> data(size);
  std::mt19937 rng(index);
  for (std::size_t i = 0; i < size; ++i)  // compressible (a ramp) but not constant (random every 16th)
    data[i] = static_cast<std::uint8_t>(i % 16 == 0 ? rng() : i % 64);
  data[0] = static_cast<std::uint8_t>(index);
  return data;
}

struct Written {
  std::uint64_t messages = 0;
};

/// Two channels: "/a" small messages every 1 ms, "/b" large ones every 10 ms; `count` of "/a".
Written writeFile(const fs::path& path, Compression compression, std::size_t chunkSize, int count) {
  WriterOptions options;
  options.compression = compression;
  options.chunkSize = chunkSize;
  Writer writer(path.string(), options);
  const std::string def = "float64 x\n";
  const auto schema =
      writer.addSchema("test_msgs/msg/A", "ros2msg", {reinterpret_cast<const std::uint8_t*>(def.data()), def.size()});
  const auto a = writer.addChannel(schema, "/a", "cdr", {{"offered_qos_profiles", ""}});
  const auto b = writer.addChannel(schema, "/b", "cdr", {});
  Written w;
  for (int i = 0; i < count; ++i) {
    writer.write(a, static_cast<std::uint32_t>(i), 1'000'000ull * (i + 1), 1'000'000ull * i, payload(i, 64));
    ++w.messages;
    if (i % 10 == 0) {
      writer.write(b, static_cast<std::uint32_t>(i / 10), 1'000'000ull * (i + 1), 1'000'000ull * i, payload(i, 20000));
      ++w.messages;
    }
  }
  writer.close();
  return w;
}

struct Collected {
  std::vector<std::uint64_t> logTimes;
  std::map<std::string, int> perTopic;
  bool payloadsIntact = true;
};

ReadReport readBack(const fs::path& path, Collected& c, const ReaderOptions& options = {}) {
  ReadHandler h;
  h.onMessage = [&](const MessageView& m, const Channel& channel) {
    ++c.perTopic[channel.topic];
    c.logTimes.push_back(m.logTime);
    const std::uint32_t index = static_cast<std::uint32_t>(m.publishTime / 1'000'000ull);
    c.payloadsIntact = c.payloadsIntact && std::ranges::equal(m.data, payload(index, m.data.size()));
    return true;
  };
  return readMcap(path.string(), h, options);
}

class McapRoundTrip : public ::testing::TestWithParam<Compression> {};

TEST_P(McapRoundTrip, EveryMessageBackWithStatisticsAndCrcs) {
  const auto path = tempFile("roundtrip_" + compressionName(GetParam()));
  const auto written = writeFile(path, GetParam(), 64 * 1024, 2000);
  Collected c;
  const auto report = readBack(path, c);
  ASSERT_FALSE(report.error) << report.error->what();
  EXPECT_TRUE(report.complete);
  EXPECT_TRUE(report.hasSummary);
  EXPECT_EQ(report.header.profile, "ros2");
  EXPECT_EQ(report.messages, written.messages);
  EXPECT_EQ(c.perTopic["/a"], 2000);
  EXPECT_EQ(c.perTopic["/b"], 200);
  EXPECT_TRUE(c.payloadsIntact);
  EXPECT_GT(report.chunks, 10u);  // 200 x 20 kB over 64 kB chunks
  ASSERT_TRUE(report.statistics);
  EXPECT_EQ(report.statistics->messageCount, written.messages);
  EXPECT_EQ(report.statistics->chunkCount, report.chunks);
  EXPECT_EQ(report.statistics->channelCount, 2u);
  EXPECT_EQ(report.statistics->messageStartTime, 1'000'000u);
  EXPECT_EQ(report.statistics->messageEndTime, 2000u * 1'000'000u);
  EXPECT_EQ(report.statistics->channelMessageCounts.at(0), 2000u);
  if (GetParam() != Compression::None) {
    EXPECT_LT(fs::file_size(path), 200u * 20000u);  // it compressed
  }
  fs::remove(path);
}

INSTANTIATE_TEST_SUITE_P(Compressions, McapRoundTrip,
                         ::testing::Values(Compression::None, Compression::Zstd, Compression::Lz4),
                         [](const auto& info) {
                           return info.param == Compression::None ? std::string("none") : compressionName(info.param);
                         });

std::vector<char> bytesOf(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), {});
}
void writeBytes(const fs::path& path, const std::vector<char>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

TEST(McapDamage, BadMagicIsNamedAtOffsetZero) {
  const auto path = tempFile("magic");
  writeFile(path, Compression::Zstd, 64 * 1024, 10);
  auto bytes = bytesOf(path);
  bytes[1] = 'X';
  writeBytes(path, bytes);
  Collected c;
  const auto report = readBack(path, c);
  ASSERT_TRUE(report.error);
  EXPECT_EQ(report.error->offset(), 0u);
  EXPECT_NE(std::string(report.error->what()).find("magic"), std::string::npos);
  EXPECT_EQ(report.messages, 0u);
  fs::remove(path);
}

TEST(McapDamage, CutFileKeepsEveryMessageBeforeTheCut) {
  const auto path = tempFile("cut");
  const auto written = writeFile(path, Compression::Lz4, 32 * 1024, 2000);
  auto bytes = bytesOf(path);
  const std::size_t cut = bytes.size() / 2;
  bytes.resize(cut);
  writeBytes(path, bytes);
  Collected c;
  const auto report = readBack(path, c);
  ASSERT_TRUE(report.error);
  EXPECT_FALSE(report.complete);
  EXPECT_LE(report.error->offset(), cut);
  EXPECT_NE(std::string(report.error->what()).find("cut"), std::string::npos) << report.error->what();
  // Every chunk wholly before the cut was delivered, intact and in order.
  EXPECT_GT(report.messages, written.messages / 3);
  EXPECT_LT(report.messages, written.messages);
  EXPECT_TRUE(c.payloadsIntact);
  EXPECT_TRUE(std::is_sorted(c.logTimes.begin(), c.logTimes.end()));
  fs::remove(path);
}

TEST(McapDamage, FlippedByteInAChunkFailsItsCrcAtTheChunkOffset) {
  const auto path = tempFile("crc");
  writeFile(path, Compression::None, 32 * 1024, 2000);
  auto bytes = bytesOf(path);
  const std::size_t at = bytes.size() * 2 / 3;
  bytes[at] = static_cast<char>(bytes[at] ^ 0x40);
  writeBytes(path, bytes);
  Collected c;
  const auto report = readBack(path, c);
  ASSERT_TRUE(report.error);
  EXPECT_LE(report.error->offset(), at);
  EXPECT_GT(report.error->offset() + 64 * 1024, at);  // the chunk holding the byte, not an earlier one
  EXPECT_GT(report.messages, 0u);
  EXPECT_TRUE(c.payloadsIntact);  // nothing damaged was delivered
  fs::remove(path);
}

TEST(McapDamage, OversizedClaimsAreRefusedBeforeAllocation) {
  const auto path = tempFile("oversize");
  writeFile(path, Compression::Zstd, 64 * 1024, 50);
  Collected c;
  ReaderOptions tight;
  tight.maxChunkBytes = 1024;  // every chunk of this file is larger
  const auto report = readBack(path, c, tight);
  ASSERT_TRUE(report.error);
  EXPECT_NE(std::string(report.error->what()).find("over the limit"), std::string::npos) << report.error->what();
  // A record length far beyond the file: the 9-byte header of the first record after the magic.
  auto bytes = bytesOf(path);
  for (int i = 0; i < 8; ++i) bytes[9 + i] = static_cast<char>(0xff);
  writeBytes(path, bytes);
  Collected c2;
  const auto second = readBack(path, c2);
  ASSERT_TRUE(second.error);
  EXPECT_EQ(second.error->offset(), 8u);
  EXPECT_NE(std::string(second.error->what()).find("left in the file"), std::string::npos);
  fs::remove(path);
}

// A small chunk claiming 1 GiB of records: refused without allocating it (the child's address space
// is limited to 512 MiB, so an allocation of the claim would fail with bad_alloc instead).
class McapBomb : public ::testing::TestWithParam<Compression> {};

TEST_P(McapBomb, ClaimedUncompressedSizeIsNotAllocated) {
  const auto path = tempFile("bomb_" + compressionName(GetParam()));
  writeFile(path, GetParam(), 64 * 1024, 20);
  auto bytes = bytesOf(path);
  // magic (8) + Header record (9 + 4 + 4 + 4 + 9 = 30): the first Chunk record at 38; its
  // uncompressed_size after opcode, length and the two times.
  ASSERT_EQ(bytes[38], 0x06);
  const std::uint64_t claim = std::uint64_t{1} << 30;
  for (int i = 0; i < 8; ++i) bytes[38 + 9 + 16 + i] = static_cast<char>(claim >> (8 * i));
  writeBytes(path, bytes);
  const pid_t child = fork();
  if (child == 0) {
#ifndef __SANITIZE_ADDRESS__  // ASan maps terabytes of shadow: an address-space limit breaks it, not us
    rlimit limit{};
    limit.rlim_cur = limit.rlim_max = std::uint64_t{512} << 20;
    setrlimit(RLIMIT_AS, &limit);
#endif
    try {
      Collected c;
      const auto report = readBack(path, c);
      _exit(report.error && std::string(report.error->what()).find("its record says 1073741824") != std::string::npos
                ? 0
                : 2);
    } catch (const std::bad_alloc&) {
      _exit(3);
    }
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "2: not reported as a size mismatch, 3: the claim was allocated";
  fs::remove(path);
}

INSTANTIATE_TEST_SUITE_P(Compressions, McapBomb, ::testing::Values(Compression::Zstd, Compression::Lz4),
                         [](const auto& info) { return compressionName(info.param); });

TEST(McapDamage, WrongSummaryCrcIsReported) {
  const auto path = tempFile("summary");
  writeFile(path, Compression::Zstd, 64 * 1024, 100);
  auto bytes = bytesOf(path);
  // The footer is the 29 bytes before the closing magic: opcode, length, two offsets, the CRC.
  const std::size_t crcAt = bytes.size() - 8 - 4;
  bytes[crcAt] = static_cast<char>(bytes[crcAt] ^ 0x01);
  writeBytes(path, bytes);
  Collected c;
  const auto report = readBack(path, c);
  ASSERT_TRUE(report.error);
  EXPECT_NE(std::string(report.error->what()).find("summary CRC"), std::string::npos) << report.error->what();
  EXPECT_EQ(report.messages, 110u);  // all messages came before the summary
  fs::remove(path);
}

// A full disk, for real: the child's file-size limit makes write() fail with EFBIG mid-recording.
TEST(McapFullDisk, RecordingStopsWithAValidFileUpToTheLastChunk) {
  const auto path = tempFile("full");
  const pid_t child = fork();
  if (child == 0) {
    rlimit limit{};
    limit.rlim_cur = limit.rlim_max = 300 * 1024;
    setrlimit(RLIMIT_FSIZE, &limit);
    try {
      WriterOptions options;
      options.compression = Compression::None;
      options.chunkSize = 40 * 1024;
      Writer writer(path.string(), options);
      const auto schema = writer.addSchema("test_msgs/msg/A", "ros2msg", {});
      const auto channel = writer.addChannel(schema, "/a", "cdr", {});
      for (std::uint32_t i = 0; i < 100000; ++i)
        writer.write(channel, i, 1'000'000ull * (i + 1), 1'000'000ull * i, payload(i, 1000));
      _exit(1);  // never ran out of room
    } catch (const WriteError& e) {
      const std::string what = e.what();
      _exit(what.find("valid MCAP") != std::string::npos ? 0 : 2);
    } catch (...) {
      _exit(3);
    }
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0) << "1: no error, 2: file not salvaged, 3: other exception";
  EXPECT_LE(fs::file_size(path), 300u * 1024u);
  Collected c;
  const auto report = readBack(path, c);
  EXPECT_FALSE(report.error) << report.error->what();
  EXPECT_TRUE(report.complete);
  EXPECT_GT(report.messages, 200u);  // ~7 chunks of 40 messages made it
  EXPECT_TRUE(c.payloadsIntact);
  ASSERT_TRUE(report.statistics);
  EXPECT_EQ(report.statistics->messageCount, report.messages);
  fs::remove(path);
}

TEST(McapWriter, RejectsUnknownChannelsAndBadOptions) {
  const auto path = tempFile("misuse");
  Writer writer(path.string());
  EXPECT_THROW(writer.write(7, 0, 0, 0, {}), std::invalid_argument);
  EXPECT_THROW(writer.addChannel(9, "/x", "cdr", {}), std::invalid_argument);
  WriterOptions tiny;
  tiny.chunkSize = 10;
  EXPECT_THROW(Writer(path.string() + ".2", tiny), std::invalid_argument);
  writer.close();
  EXPECT_THROW(writer.write(0, 0, 0, 0, {}), WriteError);
  fs::remove(path);
}

}  // namespace
}  // namespace sonoservo::mcap
