// Tests of rovercosim::logger MCAP writer/reader: round trip, truncation at every byte, CRCs,
// statistics, crash safety of committed chunks, protobuf descriptor sets.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <google/protobuf/descriptor.h>
#include <google/protobuf/descriptor.pb.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "mcap_test.pb.h"
#include "rovercosim/logger/mcap_format.hpp"
#include "rovercosim/logger/mcap_protobuf.hpp"
#include "rovercosim/logger/mcap_reader.hpp"
#include "rovercosim/logger/mcap_writer.hpp"

namespace rl = rovercosim::logger;
namespace pb = rovercosim::mcaptest;

namespace {

std::string tempPath(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return (std::filesystem::temp_directory_path() /
          ("rovercosim_mcap_" + std::string(info->name()) + "_" + name))
      .string();
}

std::vector<std::uint8_t> slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct Written {
  std::vector<rl::McapMessage> messages;
  std::vector<rl::McapWrittenChunk> chunks;
  rl::McapStatistics stats;
  std::vector<std::uint8_t> bytes;
};

pb::WheelSample sample(std::uint64_t step, int wheel, std::size_t slip_count) {
  pb::WheelSample s;
  s.set_run_id("run-42");
  s.set_step(step);
  s.set_time_s(1e-3 * static_cast<double>(step));
  s.set_wheel(static_cast<pb::WheelSample::Wheel>(1 + wheel % 6));
  s.mutable_force_n()->set_x(0.1 * static_cast<double>(step));
  s.mutable_force_n()->set_y(-2.5 * wheel);
  s.mutable_force_n()->set_z(1000.0 + static_cast<double>(step % 17));
  for (std::size_t i = 0; i < slip_count; ++i) s.add_slip(0.01 * static_cast<double>(i + step % 5));
  s.mutable_stamp()->set_seconds(static_cast<std::int64_t>(step / 1000));
  s.mutable_stamp()->set_nanos(static_cast<std::int32_t>((step % 1000) * 1000000));
  s.set_temperature_dc(-static_cast<int>(step % 300));
  return s;
}

// Writes `count` messages round-robin over 3 channels (2 schemas), 1 ms of log time apart.
Written writeRecording(const std::string& path, std::size_t count, rl::McapWriterParams params,
                       std::size_t slip_count = 4) {
  Written out;
  rl::McapWriter w(path, "x-rovercosim-test", "rovercosim-tests", params);
  const auto s_wheel = w.addSchema(pb::WheelSample::descriptor()->full_name(), "protobuf",
                                   rl::buildFileDescriptorSet(*pb::WheelSample::descriptor()));
  const auto s_event = w.addSchema(pb::RunEvent::descriptor()->full_name(), "protobuf",
                                   rl::buildFileDescriptorSet(*pb::RunEvent::descriptor()));
  const std::uint16_t ch[3] = {w.addChannel(s_wheel, "/plant/wheel", "protobuf", {{"node", "plant"}}),
                               w.addChannel(s_wheel, "/terrain/wheel", "protobuf", {}),
                               w.addChannel(s_event, "/events", "protobuf", {{"a", "1"}, {"b", "2"}})};
  for (std::size_t i = 0; i < count; ++i) {
    rl::McapMessage m;
    m.channel_id = ch[i % 3];
    m.sequence = static_cast<std::uint32_t>(i);
    m.log_time_ns = 1'000'000ull * i + 7;
    m.publish_time_ns = m.log_time_ns - 3;
    if (i % 3 == 2) {
      pb::RunEvent e;
      e.set_run_id("run-42");
      e.set_step(i);
      e.set_text("event " + std::to_string(i));
      m.data = e.SerializeAsString();
    } else {
      m.data = sample(i, static_cast<int>(i % 6), slip_count).SerializeAsString();
    }
    w.write(m.channel_id, m.sequence, m.log_time_ns, m.publish_time_ns, m.data);
    out.messages.push_back(std::move(m));
  }
  w.close();
  out.chunks = w.writtenChunks();
  out.stats = w.statistics();
  out.bytes = slurp(path);
  return out;
}

void expectSameMessage(const rl::McapMessage& a, const rl::McapMessage& b, std::size_t i) {
  EXPECT_EQ(a.channel_id, b.channel_id) << "message " << i;
  EXPECT_EQ(a.sequence, b.sequence) << "message " << i;
  EXPECT_EQ(a.log_time_ns, b.log_time_ns) << "message " << i;
  EXPECT_EQ(a.publish_time_ns, b.publish_time_ns) << "message " << i;
  EXPECT_EQ(a.data, b.data) << "message " << i;
}

// Messages a reader must recover from the first `cut` bytes: those of chunks ending by then.
std::size_t expectedMessagesAt(const Written& w, std::uint64_t cut) {
  std::size_t n = 0;
  for (const auto& c : w.chunks) {
    if (c.start_offset + c.length_bytes <= cut) n += c.message_count;
  }
  return n;
}

void checkCut(const Written& w, std::uint64_t cut) {
  const auto r = rl::readMcap(std::span(w.bytes).subspan(0, cut));
  const std::size_t expected = expectedMessagesAt(w, cut);
  ASSERT_EQ(r.messages.size(), expected) << "cut at " << cut;
  for (std::size_t i = 0; i < expected; ++i) {
    if (r.messages[i].data != w.messages[i].data || r.messages[i].log_time_ns != w.messages[i].log_time_ns) {
      FAIL() << "cut at " << cut << ": message " << i << " differs";
    }
  }
  EXPECT_EQ(r.truncated, cut != w.bytes.size()) << "cut at " << cut;
  EXPECT_LE(r.stop_offset, cut);
  EXPECT_TRUE(r.corrupt_chunk_offsets.empty()) << "cut at " << cut;
  // Every channel a recovered message uses must be known, schema included.
  for (const auto& m : r.messages) {
    auto it = r.channels.find(m.channel_id);
    ASSERT_NE(it, r.channels.end()) << "cut at " << cut;
    ASSERT_TRUE(r.schemas.count(it->second.schema_id)) << "cut at " << cut;
  }
}

rl::McapWriterParams smallChunks(std::uint64_t bytes) {
  rl::McapWriterParams p;
  p.chunk_size_bytes = bytes;
  p.chunk_wall_time_s = 0.0;  // keep chunking deterministic in tests
  p.keep_chunk_list = true;
  return p;
}

}  // namespace

TEST(McapCrc, MatchesStandardCheckValueAndChains) {
  const std::string check = "123456789";
  const auto* p = reinterpret_cast<const std::uint8_t*>(check.data());
  EXPECT_EQ(rl::crc32({p, check.size()}), 0xCBF43926u);  // CRC-32/ISO-HDLC check value
  std::vector<std::uint8_t> data(1000);
  std::mt19937 rng(1);
  for (auto& b : data) b = static_cast<std::uint8_t>(rng());
  const std::uint32_t whole = rl::crc32(data);
  const std::uint32_t chained = rl::crc32Update(rl::crc32(std::span(data).subspan(0, 333)),
                                                std::span(data).subspan(333));
  EXPECT_EQ(whole, chained);
}

TEST(McapCrc, CombineEqualsTheCrcOfTheConcatenation) {
  std::vector<std::uint8_t> data(200'000);
  std::mt19937 rng(2);
  for (auto& b : data) b = static_cast<std::uint8_t>(rng());
  const auto crcOf = [&](std::size_t from, std::size_t to) { return rl::crc32(std::span(data).subspan(from, to - from)); };
  // Splits at the ends (empty parts), at every small length and at random places.
  std::vector<std::size_t> cuts = {0, data.size()};
  for (std::size_t n = 1; n <= 64; ++n) cuts.push_back(n);
  for (int k = 0; k < 200; ++k) cuts.push_back(rng() % data.size());
  for (std::size_t cut : cuts) {
    const std::size_t end = cut + (rng() % (data.size() - cut + 1));
    EXPECT_EQ(rl::crc32Combine(crcOf(0, cut), crcOf(cut, end), end - cut), crcOf(0, end)) << cut << ".." << end;
  }
  EXPECT_EQ(rl::crc32Combine(0x12345678u, 0u, 0), 0x12345678u);  // nothing appended
}

TEST(McapRoundTrip, ManyMessagesOnSeveralChannels) {
  const auto path = tempPath("rt.mcap");
  const Written w = writeRecording(path, 3000, smallChunks(4096));
  ASSERT_GT(w.chunks.size(), 10u);
  const auto r = rl::readMcapFile(path);
  EXPECT_FALSE(r.truncated);
  EXPECT_EQ(r.stop_offset, w.bytes.size());
  EXPECT_TRUE(r.data_end_found);
  EXPECT_TRUE(r.data_crc_ok);
  EXPECT_TRUE(r.summary_crc_ok);
  EXPECT_TRUE(r.corrupt_chunk_offsets.empty());
  EXPECT_EQ(r.header.profile, "x-rovercosim-test");
  EXPECT_EQ(r.header.library, "rovercosim-tests");
  ASSERT_EQ(r.messages.size(), w.messages.size());
  for (std::size_t i = 0; i < w.messages.size(); ++i) expectSameMessage(r.messages[i], w.messages[i], i);
  ASSERT_EQ(r.channels.size(), 3u);
  ASSERT_EQ(r.schemas.size(), 2u);
  EXPECT_EQ(r.channels.at(1).topic, "/plant/wheel");
  EXPECT_EQ(r.channels.at(1).metadata.at("node"), "plant");
  EXPECT_EQ(r.channels.at(3).metadata.size(), 2u);
  EXPECT_EQ(r.schemas.at(r.channels.at(3).schema_id).name, "rovercosim.mcaptest.RunEvent");
  // Payloads decode with the generated types.
  pb::WheelSample s;
  ASSERT_TRUE(s.ParseFromString(r.messages[4].data));
  EXPECT_EQ(s.step(), 4u);
  EXPECT_EQ(r.chunk_count, w.chunks.size());
  ASSERT_EQ(r.chunk_indexes.size(), w.chunks.size());
  for (std::size_t i = 0; i < w.chunks.size(); ++i) {
    EXPECT_EQ(r.chunk_indexes[i].chunk_start_offset, w.chunks[i].start_offset);
    EXPECT_EQ(r.chunk_indexes[i].chunk_length, w.chunks[i].length_bytes);
  }
  std::filesystem::remove(path);
}

TEST(McapRoundTrip, AChunkIndexLargerThanItsMemoryPieceGoesThroughTheTemporaryFile) {
  // 1 KiB chunks: about 1,000 chunks, about 170 kB of ChunkIndex records, so the writer moves
  // them to its temporary file more than once (every 64 KiB) and streams them back at close.
  const auto path = tempPath("spill.mcap");
  const Written w = writeRecording(path, 20000, smallChunks(1024));
  ASSERT_GT(w.chunks.size(), 800u);
  const auto r = rl::readMcapFile(path);
  EXPECT_FALSE(r.truncated);
  EXPECT_TRUE(r.summary_crc_ok);
  EXPECT_TRUE(r.data_crc_ok);
  ASSERT_EQ(r.messages.size(), w.messages.size());
  ASSERT_EQ(r.chunk_indexes.size(), w.chunks.size());
  for (std::size_t i = 0; i < w.chunks.size(); ++i) {
    ASSERT_EQ(r.chunk_indexes[i].chunk_start_offset, w.chunks[i].start_offset) << "chunk " << i;
    ASSERT_EQ(r.chunk_indexes[i].chunk_length, w.chunks[i].length_bytes) << "chunk " << i;
  }
  ASSERT_TRUE(r.statistics.has_value());
  EXPECT_EQ(r.statistics->chunk_count, w.chunks.size());
  std::filesystem::remove(path);
}

TEST(McapRoundTrip, SummaryStatisticsMatchCounts) {
  const auto path = tempPath("stats.mcap");
  const Written w = writeRecording(path, 1001, smallChunks(2048));
  const auto r = rl::readMcapFile(path);
  ASSERT_TRUE(r.statistics.has_value());
  const auto& st = *r.statistics;
  EXPECT_EQ(st.message_count, r.messages.size());
  EXPECT_EQ(st.chunk_count, r.chunk_count);
  EXPECT_EQ(st.channel_count, r.channels.size());
  EXPECT_EQ(st.schema_count, r.schemas.size());
  std::map<std::uint16_t, std::uint64_t> counts;
  std::uint64_t t_min = UINT64_MAX, t_max = 0;
  for (const auto& m : r.messages) {
    ++counts[m.channel_id];
    t_min = std::min(t_min, m.log_time_ns);
    t_max = std::max(t_max, m.log_time_ns);
  }
  EXPECT_EQ(st.channel_message_counts, counts);
  EXPECT_EQ(st.message_start_time_ns, t_min);
  EXPECT_EQ(st.message_end_time_ns, t_max);
  std::filesystem::remove(path);
}

TEST(McapTruncation, CutAtEveryByteKeepsCompleteChunks) {
  const auto path = tempPath("cut.mcap");
  const Written w = writeRecording(path, 240, smallChunks(1024), 1);
  ASSERT_GT(w.chunks.size(), 5u);
  for (std::uint64_t cut = 0; cut <= w.bytes.size(); ++cut) {
    checkCut(w, cut);
    if (::testing::Test::HasFatalFailure()) return;
  }
  std::filesystem::remove(path);
}

TEST(McapTruncation, DenseSampleOfLargeFile) {
  const auto path = tempPath("cutlarge.mcap");
  const Written w = writeRecording(path, 6000, smallChunks(64 * 1024), 30);
  ASSERT_GT(w.bytes.size(), 1'000'000u);
  std::set<std::uint64_t> cuts;
  for (const auto& c : w.chunks) {  // around every chunk end, where the answer changes
    const std::uint64_t end = c.start_offset + c.length_bytes;
    for (std::uint64_t d : {0, 1, 2, 9}) {
      cuts.insert(end - d);
      cuts.insert(end + d);
    }
  }
  std::mt19937_64 rng(7);
  for (int i = 0; i < 60; ++i) cuts.insert(rng() % w.bytes.size());
  for (std::uint64_t d = 0; d < 64; ++d) cuts.insert(w.bytes.size() - d);  // summary and footer
  for (std::uint64_t cut : cuts) {
    if (cut > w.bytes.size()) continue;
    checkCut(w, cut);
    if (::testing::Test::HasFatalFailure()) return;
  }
  std::filesystem::remove(path);
}

TEST(McapCrashSafety, CommittedChunksAreOnDiskBeforeClose) {
  const auto path = tempPath("crash.mcap");
  rl::McapWriterParams p = smallChunks(1 << 20);
  p.chunk_duration_ns = 500'000'000;  // 0.5 s of log time per chunk
  std::vector<std::string> payloads;
  {
    rl::McapWriter w(path, "", "rovercosim", p);
    const auto s = w.addSchema("rovercosim.mcaptest.RunEvent", "protobuf",
                               rl::buildFileDescriptorSet(*pb::RunEvent::descriptor()));
    const auto ch = w.addChannel(s, "/events");
    const std::size_t n = 2300;  // 2.3 s at 1 kHz
    for (std::size_t i = 0; i < n; ++i) {
      payloads.push_back("payload-" + std::to_string(i));
      w.write(ch, static_cast<std::uint32_t>(i), 1'000'000ull * i, 1'000'000ull * i, payloads.back());
    }
    // Read the file while the writer still holds it open, as after a kill.
    const auto r = rl::readMcapFile(path);
    EXPECT_TRUE(r.truncated);
    std::size_t committed = 0;
    for (const auto& c : w.writtenChunks()) committed += c.message_count;
    EXPECT_EQ(w.writtenChunks().size(), n / 500);  // each chunk spans 0.5 s of log time
    ASSERT_EQ(r.messages.size(), committed);
    EXPECT_GE(committed, n - 500);  // at most one chunk (0.5 s) lost
    for (std::size_t i = 0; i < committed; ++i) ASSERT_EQ(r.messages[i].data, payloads[i]);
    for (const auto& c : w.writtenChunks()) EXPECT_LE(c.message_count, 500u);
    ASSERT_EQ(r.channels.size(), 1u);
    EXPECT_EQ(r.channels.begin()->second.topic, "/events");
  }
  const auto r = rl::readMcapFile(path);
  EXPECT_FALSE(r.truncated);
  EXPECT_EQ(r.messages.size(), payloads.size());
  std::filesystem::remove(path);
}

TEST(McapCrashSafety, SigkillLosesOnlyTheOpenChunk) {
  const auto path = tempPath("sigkill.mcap");
  // Chunks (~10 x 40 bytes) far smaller than the stdio buffer: without the fflush after each
  // chunk, the last committed chunks would still sit in user space when the process dies.
  rl::McapWriterParams p = smallChunks(1 << 20);
  p.chunk_duration_ns = 10'000'000;             // 10 ms of log time per chunk
  constexpr std::size_t kPerChunk = 10;         // 1 message per ms
  constexpr std::size_t kWritten = 1007;        // 100 chunks committed, 7 messages open
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // Child: record, then die without close() or destructors, as a crashed logger would.
    rl::McapWriter w(path, "", "rovercosim", p);
    const auto ch = w.addChannel(0, "/raw", "x-bytes");
    for (std::size_t i = 0; i < kWritten; ++i) {
      w.write(ch, static_cast<std::uint32_t>(i), 1'000'000ull * i, 1'000'000ull * i, std::string(8, 'a' + i % 26));
    }
    kill(getpid(), SIGKILL);
    _exit(3);  // not reached
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  const auto r = rl::readMcapFile(path);
  EXPECT_TRUE(r.truncated);
  EXPECT_EQ(r.chunk_count, kWritten / kPerChunk);
  ASSERT_EQ(r.messages.size(), (kWritten / kPerChunk) * kPerChunk);
  for (std::size_t i = 0; i < r.messages.size(); ++i) {
    ASSERT_EQ(r.messages[i].sequence, i);
    ASSERT_EQ(r.messages[i].data, std::string(8, 'a' + i % 26));
  }
  std::filesystem::remove(path);
}

TEST(McapWriter, WallClockBoundsChunkAge) {
  const auto path = tempPath("wall.mcap");
  rl::McapWriterParams p = smallChunks(1 << 20);
  p.chunk_duration_ns = 3'600'000'000'000ull;  // log time never closes a chunk here
  p.chunk_wall_time_s = 0.002;
  rl::McapWriter w(path, "", "rovercosim", p);
  const auto ch = w.addChannel(0, "/raw", "x-bytes");
  for (std::uint32_t i = 0; i < 6; ++i) {
    w.write(ch, i, i, i, std::string("slow sim"));
    std::this_thread::sleep_for(std::chrono::milliseconds(4));
  }
  // Each write finds the open chunk older than 2 ms and commits it first.
  EXPECT_EQ(w.writtenChunks().size(), 5u);
  w.close();
  std::filesystem::remove(path);
}

TEST(McapCrc, CorruptChunkIsReportedAndDropped) {
  const auto path = tempPath("crc.mcap");
  Written w = writeRecording(path, 600, smallChunks(2048));
  ASSERT_GE(w.chunks.size(), 3u);
  const auto& victim = w.chunks[1];
  std::vector<std::uint8_t> bad = w.bytes;
  bad[victim.start_offset + victim.length_bytes - 5] ^= 0x40;  // inside a message payload
  const auto r = rl::readMcap(bad);
  ASSERT_EQ(r.corrupt_chunk_offsets.size(), 1u);
  EXPECT_EQ(r.corrupt_chunk_offsets[0], victim.start_offset);
  EXPECT_EQ(r.messages.size(), w.messages.size() - victim.message_count);
  EXPECT_FALSE(r.data_crc_ok);  // the data section CRC covers the chunk too
  EXPECT_TRUE(r.summary_crc_ok);
  EXPECT_FALSE(r.truncated);
  // Messages before and after the damaged chunk are intact and in order.
  const std::size_t first = w.chunks[0].message_count;
  expectSameMessage(r.messages[first - 1], w.messages[first - 1], first - 1);
  expectSameMessage(r.messages[first], w.messages[first + victim.message_count], first);
  std::filesystem::remove(path);
}

TEST(McapReader, MalformedChunkWithoutCrcIsDroppedWhole) {
  const auto path = tempPath("malformed.mcap");
  rl::McapWriterParams p = smallChunks(2048);
  p.compute_crcs = false;  // CRC 0 = "not available": only the framing can catch the damage
  Written w = writeRecording(path, 300, p);
  ASSERT_GE(w.chunks.size(), 2u);
  std::vector<std::uint8_t> bad = w.bytes;
  // Chunk body: 3 x u64 times/size, u32 crc, u32 "" compression, u64 records length = 36 bytes
  // after the 9-byte record prefix; the first inner record's length is the u64 after its opcode.
  const std::uint64_t first_inner = w.chunks[0].start_offset + 9 + 36;
  bad[first_inner + 1 + 7] = 0x7F;  // absurd inner record length
  const auto r = rl::readMcap(bad);
  ASSERT_EQ(r.corrupt_chunk_offsets.size(), 1u);
  EXPECT_EQ(r.corrupt_chunk_offsets[0], w.chunks[0].start_offset);
  EXPECT_EQ(r.messages.size(), w.messages.size() - w.chunks[0].message_count);
  EXPECT_EQ(r.messages.front().sequence, w.messages[w.chunks[0].message_count].sequence);
  EXPECT_FALSE(r.truncated);
  EXPECT_EQ(r.channels.size(), 3u);  // restored from the summary copies
  // The same damage in a cut file (no summary): the dropped chunk's channels are gone too.
  const auto cut = rl::readMcap(std::span(bad).subspan(0, w.chunks[1].start_offset + w.chunks[1].length_bytes));
  EXPECT_TRUE(cut.truncated);
  EXPECT_EQ(cut.messages.size(), w.chunks[1].message_count);
  // Chunk 0 held all three channels' first messages, hence all Schema/Channel records.
  ASSERT_GE(w.chunks[0].message_count, 3u);
  EXPECT_TRUE(cut.channels.empty());
  EXPECT_TRUE(cut.schemas.empty());
  std::filesystem::remove(path);
}

TEST(McapCrc, CorruptSummaryIsReported) {
  const auto path = tempPath("crcsum.mcap");
  Written w = writeRecording(path, 100, smallChunks(2048));
  std::vector<std::uint8_t> bad = w.bytes;
  bad[bad.size() - 8 - 29 - 40] ^= 0x01;  // inside the summary offset section
  const auto r = rl::readMcap(bad);
  EXPECT_FALSE(r.summary_crc_ok);
  EXPECT_TRUE(r.data_crc_ok);
  EXPECT_EQ(r.messages.size(), w.messages.size());
  std::filesystem::remove(path);
}

TEST(McapWriter, TimeBasedChunkingBoundsChunkSpan) {
  const auto path = tempPath("time.mcap");
  rl::McapWriterParams p = smallChunks(1 << 30);
  p.chunk_duration_ns = 250'000'000;
  const Written w = writeRecording(path, 1200, p);  // 1.2 s at 1 kHz
  const auto r = rl::readMcap(w.bytes);
  ASSERT_EQ(r.chunk_indexes.size(), w.chunks.size());
  EXPECT_EQ(w.chunks.size(), 5u);  // ceil(1.2 s / 0.25 s)
  for (const auto& c : r.chunk_indexes) {
    EXPECT_LT(c.message_end_time_ns - c.message_start_time_ns, p.chunk_duration_ns);
  }
  std::filesystem::remove(path);
}

TEST(McapWriter, EmptyRecordingIsValid) {
  const auto path = tempPath("empty.mcap");
  { rl::McapWriter w(path); }
  const auto r = rl::readMcapFile(path);
  EXPECT_FALSE(r.truncated);
  ASSERT_TRUE(r.statistics.has_value());
  EXPECT_EQ(r.statistics->message_count, 0u);
  EXPECT_EQ(r.header.library, "rovercosim");
  std::filesystem::remove(path);
}

TEST(McapWriter, RejectsBadInput) {
  rl::McapWriterParams p;
  p.chunk_size_bytes = 10;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = {};
  p.chunk_wall_time_s = -1.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  const auto path = tempPath("bad.mcap");
  rl::McapWriter w(path);
  EXPECT_THROW(w.addChannel(5, "/x"), std::invalid_argument);
  EXPECT_THROW(w.addChannel(0, ""), std::invalid_argument);
  EXPECT_THROW(w.write(1, 0, 0, 0, std::string("x")), std::invalid_argument);
  w.close();
  EXPECT_THROW(w.write(1, 0, 0, 0, std::string("x")), std::logic_error);
  std::filesystem::remove(path);
}

TEST(McapReader, RejectsNonMcapBytes) {
  const std::vector<std::uint8_t> junk = {'h', 'e', 'l', 'l', 'o', 0, 0, 0, 0, 0};
  EXPECT_THROW(rl::readMcap(junk), std::invalid_argument);
  const std::vector<std::uint8_t> prefix(rl::kMcapMagic, rl::kMcapMagic + 3);
  EXPECT_TRUE(rl::readMcap(prefix).truncated);
}

TEST(McapProtobuf, DescriptorSetHoldsDependenciesFirst) {
  const std::string bytes = rl::buildFileDescriptorSet(*pb::WheelSample::descriptor());
  google::protobuf::FileDescriptorSet set;
  ASSERT_TRUE(set.ParseFromString(bytes));
  ASSERT_EQ(set.file_size(), 3);  // timestamp.proto, mcap_test_common.proto, mcap_test.proto
  std::set<std::string> earlier;
  for (const auto& f : set.file()) {
    for (const auto& dep : f.dependency()) EXPECT_TRUE(earlier.count(dep)) << f.name() << " before " << dep;
    EXPECT_TRUE(earlier.insert(f.name()).second) << "duplicate " << f.name();
  }
  EXPECT_EQ(set.file(set.file_size() - 1).name(), pb::WheelSample::descriptor()->file()->name());
  // The set alone is enough to rebuild the type.
  google::protobuf::DescriptorPool pool;
  for (const auto& f : set.file()) ASSERT_NE(pool.BuildFile(f), nullptr) << f.name();
  const auto* d = pool.FindMessageTypeByName("rovercosim.mcaptest.WheelSample");
  ASSERT_NE(d, nullptr);
  EXPECT_NE(d->FindFieldByName("stamp"), nullptr);
}
