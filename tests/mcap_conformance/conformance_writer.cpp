// Conformance fixture for the official MCAP TypeScript reader (@mcap/core):
//   mcap_conformance_writer write FILE.mcap CUT.mcap   writes a known recording (and a copy cut
//                                                       inside its last chunk, as after a crash)
//   mcap_conformance_writer verify DECODED.json CUT_DECODED.json CUT_MESSAGES
//                                                       checks what check.mjs decoded against
//                                                       the same recording, regenerated here
//   mcap_conformance_writer readts FILE.mcap [chunked]  reads a file from write_ts.mjs (the
//                                                       official writer) with our reader
// The recording is a pure function of the message index, so "what was written" needs no file.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mcap_test.pb.h"
#include "rovercosim/logger/mcap_protobuf.hpp"
#include "rovercosim/logger/mcap_reader.hpp"
#include "rovercosim/logger/mcap_writer.hpp"

namespace rl = rovercosim::logger;
namespace pb = rovercosim::mcaptest;
using nlohmann::json;

namespace {

constexpr std::size_t kMessages = 3000;        // 0.75 s at 4 messages per simulated ms
constexpr std::uint64_t kStepNs = 250'000;     // log time between messages [ns]
constexpr std::uint64_t kStartNs = 1'700'000'000'000'000'000ull;  // a unix-epoch-like start [ns]

struct Topic {
  const char* topic;
  bool is_event;
};
constexpr Topic kTopics[3] = {{"/plant/wheel", false}, {"/terrain/wheel", false}, {"/events", true}};

int channelOf(std::size_t i) { return i % 7 == 3 ? 2 : static_cast<int>(i % 2); }

pb::WheelSample wheelSample(std::size_t i) {
  pb::WheelSample s;
  s.set_run_id("conformance-run");
  s.set_step(i / 4);
  s.set_time_s(static_cast<double>(i) * 2.5e-4);
  s.set_wheel(static_cast<pb::WheelSample::Wheel>(1 + i % 6));
  s.mutable_force_n()->set_x(std::sin(0.01 * static_cast<double>(i)) * 123.456);
  s.mutable_force_n()->set_y(-0.1 * static_cast<double>(i));
  s.mutable_force_n()->set_z(1.0 / 3.0 + static_cast<double>(i));
  for (std::size_t k = 0; k < i % 4; ++k) s.add_slip(0.05 * static_cast<double>(k) + 1e-9 * static_cast<double>(i));
  s.mutable_stamp()->set_seconds(static_cast<std::int64_t>(1'700'000'000 + i / 4000));
  s.mutable_stamp()->set_nanos(static_cast<std::int32_t>((i % 4000) * 250'000));
  s.set_temperature_dc(static_cast<std::int32_t>(i % 500) - 250);
  return s;
}

pb::RunEvent runEvent(std::size_t i) {
  pb::RunEvent e;
  e.set_run_id("conformance-run");
  e.set_step(i / 4);
  e.set_text("event #" + std::to_string(i) + " \xC3\xA9t\xC3\xA9");  // non-ASCII UTF-8
  return e;
}

std::map<std::string, std::string> metadataOf(int ch) {
  if (ch == 0) return {{"node", "plant"}, {"run_id", "conformance-run"}};
  if (ch == 1) return {{"node", "terrain"}};
  return {};
}

int write(const std::string& path, const std::string& cut_path) {
  rl::McapWriterParams params;
  params.keep_chunk_list = true;
  params.chunk_size_bytes = 32 * 1024;  // several chunks in a small file
  params.chunk_wall_time_s = 0.0;
  std::vector<rl::McapWrittenChunk> chunks;
  {
    rl::McapWriter w(path, "", "rovercosim-conformance", params);
    const auto s_wheel = w.addSchema(pb::WheelSample::descriptor()->full_name(), "protobuf",
                                     rl::buildFileDescriptorSet(*pb::WheelSample::descriptor()));
    const auto s_event = w.addSchema(pb::RunEvent::descriptor()->full_name(), "protobuf",
                                     rl::buildFileDescriptorSet(*pb::RunEvent::descriptor()));
    std::uint16_t ids[3];
    for (int c = 0; c < 3; ++c) {
      ids[c] = w.addChannel(kTopics[c].is_event ? s_event : s_wheel, kTopics[c].topic, "protobuf", metadataOf(c));
    }
    for (std::size_t i = 0; i < kMessages; ++i) {
      const int c = channelOf(i);
      const std::string bytes = kTopics[c].is_event ? runEvent(i).SerializeAsString() : wheelSample(i).SerializeAsString();
      const std::uint64_t t = kStartNs + kStepNs * i;
      w.write(ids[c], static_cast<std::uint32_t>(i), t, t - 1000, bytes);
    }
    w.close();
    chunks = w.writtenChunks();
  }
  if (chunks.size() < 2) {
    std::cerr << "expected several chunks, got " << chunks.size() << "\n";
    return 1;
  }
  // Crash copy: cut in the middle of the last chunk; readers must keep the earlier chunks.
  std::filesystem::copy_file(path, cut_path, std::filesystem::copy_options::overwrite_existing);
  const auto& last = chunks.back();
  std::filesystem::resize_file(cut_path, last.start_offset + last.length_bytes / 2);
  std::uint64_t kept = 0;
  for (std::size_t c = 0; c + 1 < chunks.size(); ++c) kept += chunks[c].message_count;
  std::cout << json{{"messages", kMessages}, {"chunks", chunks.size()}, {"cut_messages", kept}}.dump() << "\n";
  return 0;
}

// ---- verification ----------------------------------------------------------------------

struct Checker {
  int errors = 0;
  std::string where;
  template <typename A, typename B>
  void eq(const A& actual, const B& expected, const std::string& what) {
    if (!(actual == expected)) {
      if (errors < 20) {
        std::cerr << "MISMATCH " << where << " " << what << ": got " << json(actual).dump() << " expected "
                  << json(expected).dump() << "\n";
      }
      ++errors;
    }
  }
};

std::string str64(std::uint64_t v) { return std::to_string(v); }

void checkWheel(Checker& ck, const json& v, const pb::WheelSample& e) {
  ck.eq(v.at("run_id").get<std::string>(), e.run_id(), "run_id");
  ck.eq(v.at("step").get<std::string>(), str64(e.step()), "step");
  ck.eq(v.at("time_s").get<double>(), e.time_s(), "time_s");
  ck.eq(v.at("wheel").get<std::string>(), pb::WheelSample::Wheel_Name(e.wheel()), "wheel");
  ck.eq(v.at("force_N").at("x").get<double>(), e.force_n().x(), "force_N.x");
  ck.eq(v.at("force_N").at("y").get<double>(), e.force_n().y(), "force_N.y");
  ck.eq(v.at("force_N").at("z").get<double>(), e.force_n().z(), "force_N.z");
  const std::vector<double> slip(e.slip().begin(), e.slip().end());
  ck.eq(v.at("slip").get<std::vector<double>>(), slip, "slip");
  ck.eq(v.at("stamp").at("seconds").get<std::string>(), std::to_string(e.stamp().seconds()), "stamp.seconds");
  ck.eq(v.at("stamp").at("nanos").get<std::int64_t>(), std::int64_t{e.stamp().nanos()}, "stamp.nanos");
  ck.eq(v.at("temperature_dC").get<std::int64_t>(), std::int64_t{e.temperature_dc()}, "temperature_dC");
}

void checkEvent(Checker& ck, const json& v, const pb::RunEvent& e) {
  ck.eq(v.at("run_id").get<std::string>(), e.run_id(), "run_id");
  ck.eq(v.at("step").get<std::string>(), str64(e.step()), "step");
  ck.eq(v.at("text").get<std::string>(), e.text(), "text");
}

// One reader's view: {schemas, channels, messages[...], statistics?}; `count` messages expected.
void checkView(Checker& ck, const json& view, std::size_t count, bool expect_statistics) {
  const std::string reader = ck.where;
  std::map<int, std::string> topic_by_channel;
  std::map<std::string, std::string> schema_by_topic;
  for (const auto& c : view.at("channels")) {
    topic_by_channel[c.at("id").get<int>()] = c.at("topic").get<std::string>();
    schema_by_topic[c.at("topic").get<std::string>()] = c.at("schemaName").get<std::string>();
    ck.eq(c.at("messageEncoding").get<std::string>(), std::string("protobuf"), "messageEncoding");
    ck.eq(c.at("schemaEncoding").get<std::string>(), std::string("protobuf"), "schemaEncoding");
    for (int k = 0; k < 3; ++k) {
      if (c.at("topic") == kTopics[k].topic) {
        ck.eq(c.at("metadata").get<std::map<std::string, std::string>>(), metadataOf(k), "metadata");
      }
    }
  }
  ck.eq(topic_by_channel.size(), std::size_t{3}, "channel count");
  ck.eq(schema_by_topic["/events"], pb::RunEvent::descriptor()->full_name(), "schema of /events");
  ck.eq(schema_by_topic["/plant/wheel"], pb::WheelSample::descriptor()->full_name(), "schema of /plant/wheel");
  const auto& msgs = view.at("messages");
  ck.eq(msgs.size(), count, "message count");
  for (std::size_t i = 0; i < std::min(count, msgs.size()); ++i) {
    const json& m = msgs[i];
    ck.where = reader + " message " + std::to_string(i);
    const int c = channelOf(i);
    const std::uint64_t t = kStartNs + kStepNs * i;
    ck.eq(topic_by_channel[m.at("channelId").get<int>()], std::string(kTopics[c].topic), "topic");
    ck.eq(m.at("sequence").get<std::uint64_t>(), std::uint64_t{i}, "sequence");
    ck.eq(m.at("logTime").get<std::string>(), str64(t), "logTime");
    ck.eq(m.at("publishTime").get<std::string>(), str64(t - 1000), "publishTime");
    if (kTopics[c].is_event) {
      checkEvent(ck, m.at("value"), runEvent(i));
    } else {
      checkWheel(ck, m.at("value"), wheelSample(i));
    }
  }
  ck.where = reader;
  if (expect_statistics) {
    const json& st = view.at("statistics");
    ck.eq(st.at("messageCount").get<std::string>(), str64(count), "statistics.messageCount");
    ck.eq(st.at("channelCount").get<std::uint64_t>(), std::uint64_t{3}, "statistics.channelCount");
    ck.eq(st.at("schemaCount").get<std::uint64_t>(), std::uint64_t{2}, "statistics.schemaCount");
  }
}

int verify(const std::string& decoded_path, const std::string& cut_decoded_path, std::size_t cut_messages) {
  std::ifstream in(decoded_path);
  const json doc = json::parse(in);
  std::ifstream in_cut(cut_decoded_path);
  const json cut = json::parse(in_cut);
  Checker ck;
  ck.where = "indexed";
  checkView(ck, doc.at("indexed"), kMessages, true);
  ck.where = "stream";
  checkView(ck, doc.at("stream"), kMessages, true);
  ck.eq(doc.at("stream").at("done").get<bool>(), true, "stream reader reached the end magic");
  ck.eq(doc.at("indexed").at("dataSectionCrcOk").get<bool>(), true, "data section CRC");
  ck.eq(doc.at("indexed").at("chunkIndexes").get<std::uint64_t>(),
        std::stoull(doc.at("indexed").at("statistics").at("chunkCount").dump()), "chunk indexes vs statistics");
  ck.where = "stream(cut file)";
  checkView(ck, cut.at("stream"), cut_messages, false);
  ck.eq(cut.at("stream").at("done").get<bool>(), false, "cut file is not complete");
  if (ck.errors > 0) {
    std::cerr << ck.errors << " mismatches\n";
    return 1;
  }
  std::cout << "conformance OK: " << kMessages << " messages decoded identically by McapIndexedReader and "
            << "McapStreamReader; " << cut_messages << " recovered from the cut file\n";
  return 0;
}

// ---- our reader on files from the official TypeScript writer ------------------------------

int readTs(const std::string& path, bool chunked) {
  constexpr std::size_t kTsMessages = 700;  // as in write_ts.mjs
  const rl::McapReadResult r = rl::readMcapFile(path);
  Checker ck;
  ck.where = path;
  ck.eq(r.truncated, false, "truncated");
  ck.eq(r.corrupt_chunk_offsets.size(), std::size_t{0}, "corrupt chunks");
  ck.eq(r.data_crc_ok, true, "data CRC");
  ck.eq(r.summary_crc_ok, true, "summary CRC");
  ck.eq(r.header.library, std::string("mcap-ts-conformance"), "library");
  ck.eq(r.messages.size(), kTsMessages, "message count");
  ck.eq(r.chunk_count > 1, chunked, "has several chunks");
  std::map<std::string, std::uint16_t> channel_by_topic;
  for (const auto& [id, c] : r.channels) channel_by_topic[c.topic] = id;
  ck.eq(channel_by_topic.size(), std::size_t{2}, "channel count");
  if (channel_by_topic.count("/ts/a")) {
    const auto& a = r.channels.at(channel_by_topic["/ts/a"]);
    ck.eq(a.metadata, std::map<std::string, std::string>{{"k", "v"}}, "metadata of /ts/a");
    ck.eq(a.message_encoding, std::string("json"), "message encoding");
    ck.eq(r.schemas.count(a.schema_id), std::size_t{1}, "schema of /ts/a present");
    if (r.schemas.count(a.schema_id)) ck.eq(r.schemas.at(a.schema_id).name, std::string("ts.Sample"), "schema name");
  }
  for (std::size_t i = 0; i < std::min(kTsMessages, r.messages.size()); ++i) {
    const auto& m = r.messages[i];
    ck.where = path + " message " + std::to_string(i);
    ck.eq(m.channel_id, channel_by_topic[i % 3 == 0 ? "/ts/b" : "/ts/a"], "channel");
    ck.eq(m.sequence, static_cast<std::uint32_t>(i), "sequence");
    ck.eq(m.log_time_ns, 1'000'000ull * i + 5, "log_time");
    ck.eq(m.publish_time_ns, 1'000'000ull * i + 6, "publish_time");
    const json v = json::parse(m.data);
    ck.eq(v.at("i").get<std::size_t>(), i, "payload.i");
    ck.eq(v.at("s").get<std::string>(), std::string(i % 50, 'x'), "payload.s");
  }
  ck.where = path;
  ck.eq(r.statistics.has_value(), true, "statistics present");
  if (r.statistics) {
    ck.eq(r.statistics->message_count, std::uint64_t{kTsMessages}, "statistics.message_count");
    ck.eq(r.statistics->attachment_count, std::uint32_t{1}, "statistics.attachment_count");
    ck.eq(r.statistics->metadata_count, std::uint32_t{1}, "statistics.metadata_count");
    ck.eq(std::uint64_t{r.statistics->chunk_count}, r.chunk_count, "statistics.chunk_count");
  }
  if (ck.errors > 0) {
    std::cerr << ck.errors << " mismatches reading " << path << "\n";
    return 1;
  }
  std::cout << "our reader OK on " << path << ": " << r.messages.size() << " messages, " << r.chunk_count
            << " chunks\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "write" && argc == 4) return write(argv[2], argv[3]);
    if (mode == "verify" && argc == 5) return verify(argv[2], argv[3], std::stoull(argv[4]));
    if (mode == "readts" && (argc == 3 || argc == 4)) return readTs(argv[2], argc == 4 && std::string(argv[3]) == "chunked");
    std::cerr << "usage: " << argv[0] << " write FILE.mcap CUT.mcap | verify DECODED.json CUT_DECODED.json CUT_MESSAGES | readts FILE.mcap [chunked]\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
