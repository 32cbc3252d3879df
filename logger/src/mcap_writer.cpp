// MCAP writer. Layout written (spec "Multiple Messages with Chunk Indices" diagram):
//   Magic Header [Chunk MessageIndex*]* DataEnd | Schema* Channel* Statistics ChunkIndex* |
//   SummaryOffset* Footer Magic
// Schema and Channel records also go into the chunk holding a channel's first message, so a
// file cut before the summary is still self-describing.
#include "rovercosim/logger/mcap_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <utility>

#include "mcap_bytes.hpp"

namespace rovercosim::logger {
namespace {

/// Streams the first `bytes` bytes of `spill` (the chunk index written aside) to `out`, in blocks.
void readBack(std::FILE* spill, std::uint64_t bytes, const std::function<void(std::span<const std::uint8_t>)>& out) {
  if (std::fflush(spill) != 0 || std::fseek(spill, 0, SEEK_SET) != 0) {
    throw std::runtime_error("McapWriter: reading back the chunk index failed");
  }
  std::vector<std::uint8_t> block(64 * 1024);
  for (std::uint64_t left = bytes; left > 0;) {
    const std::size_t n = std::fread(block.data(), 1, std::min<std::uint64_t>(left, block.size()), spill);
    if (n == 0) throw std::runtime_error("McapWriter: reading back the chunk index failed");
    out(std::span<const std::uint8_t>(block.data(), n));
    left -= n;
  }
}

using detail::ByteWriter;

constexpr auto op(McapOpcode o) { return static_cast<std::uint8_t>(o); }

/// The chunk index is moved to its temporary file in pieces of this size.
constexpr std::size_t kIndexSpillBytes = 64 * 1024;

void appendSchema(ByteWriter& w, const McapSchema& s) {
  const auto at = w.beginRecord(op(McapOpcode::kSchema));
  w.u16(s.id);
  w.str(s.name);
  w.str(s.encoding);
  w.str(s.data);  // uint32 length-prefixed bytes: same wire form as a String
  w.endRecord(at);
}

void appendChannel(ByteWriter& w, const McapChannel& c) {
  const auto at = w.beginRecord(op(McapOpcode::kChannel));
  w.u16(c.id);
  w.u16(c.schema_id);
  w.str(c.topic);
  w.str(c.message_encoding);
  w.strMap(c.metadata);
  w.endRecord(at);
}

void appendStatistics(ByteWriter& w, const McapStatistics& s) {
  const auto at = w.beginRecord(op(McapOpcode::kStatistics));
  w.u64(s.message_count);
  w.u16(s.schema_count);
  w.u32(s.channel_count);
  w.u32(s.attachment_count);
  w.u32(s.metadata_count);
  w.u32(s.chunk_count);
  w.u64(s.message_start_time_ns);
  w.u64(s.message_end_time_ns);
  w.u16u64Map(s.channel_message_counts);
  w.endRecord(at);
}

void appendChunkIndex(ByteWriter& w, const McapChunkIndex& c) {
  const auto at = w.beginRecord(op(McapOpcode::kChunkIndex));
  w.u64(c.message_start_time_ns);
  w.u64(c.message_end_time_ns);
  w.u64(c.chunk_start_offset);
  w.u64(c.chunk_length);
  w.u16u64Map(c.message_index_offsets);
  w.u64(c.message_index_length);
  w.str(c.compression);
  w.u64(c.compressed_size);
  w.u64(c.uncompressed_size);
  w.endRecord(at);
}

std::span<const std::uint8_t> asBytes(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

}  // namespace

void McapWriterParams::validate() const {
  if (chunk_size_bytes < 1024 || chunk_size_bytes > (1ull << 30)) {
    throw std::invalid_argument("McapWriterParams.chunk_size_bytes = " +
                                std::to_string(chunk_size_bytes) + " outside [1024, 2^30]");
  }
  if (chunk_duration_ns < 1000 || chunk_duration_ns > 3'600'000'000'000ull) {
    throw std::invalid_argument("McapWriterParams.chunk_duration_ns = " +
                                std::to_string(chunk_duration_ns) + " outside [1e3, 3.6e12]");
  }
  if (!std::isfinite(chunk_wall_time_s) || chunk_wall_time_s < 0.0 || chunk_wall_time_s > 3600.0) {
    throw std::invalid_argument("McapWriterParams.chunk_wall_time_s = " +
                                std::to_string(chunk_wall_time_s) + " outside [0, 3600]");
  }
}

McapWriter::McapWriter(const std::string& path, std::string profile, std::string library,
                       McapWriterParams params)
    : params_(params) {
  params_.validate();
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) throw std::runtime_error("McapWriter: cannot open '" + path + "' for writing");
  scratch_.clear();
  ByteWriter w(scratch_);
  w.raw(kMcapMagic, sizeof kMcapMagic);
  const auto at = w.beginRecord(op(McapOpcode::kHeader));
  w.str(profile);
  w.str(library);
  w.endRecord(at);
  writeData(scratch_);
  if (std::fflush(file_) != 0) throw std::runtime_error("McapWriter: fflush failed");
}

McapWriter::~McapWriter() {
  try {
    close();
  } catch (...) {
    // A destructor must not throw; the file keeps every chunk committed so far.
    if (file_ != nullptr) std::fclose(file_);
    file_ = nullptr;
  }
  if (index_spill_ != nullptr) std::fclose(index_spill_);
}

std::uint16_t McapWriter::addSchema(const std::string& name, const std::string& encoding,
                                    const std::string& data) {
  if (name.empty()) throw std::invalid_argument("McapWriter::addSchema: name must not be empty");
  if (encoding.empty() && !data.empty()) {
    throw std::invalid_argument("McapWriter::addSchema: data must be empty when encoding is \"\"");
  }
  if (schemas_.size() >= 0xFFFF) throw std::invalid_argument("McapWriter::addSchema: more than 65535 schemas");
  McapSchema s;
  s.id = static_cast<std::uint16_t>(schemas_.size() + 1);  // 0 is reserved for "no schema"
  s.name = name;
  s.encoding = encoding;
  s.data = data;
  schemas_.push_back(std::move(s));
  schema_in_file_.push_back(false);
  return schemas_.back().id;
}

std::uint16_t McapWriter::addChannel(std::uint16_t schema_id, const std::string& topic,
                                     const std::string& message_encoding,
                                     const std::map<std::string, std::string>& metadata) {
  if (schema_id > schemas_.size()) {
    throw std::invalid_argument("McapWriter::addChannel: schema_id = " + std::to_string(schema_id) +
                                " not in [0, " + std::to_string(schemas_.size()) + "]");
  }
  if (topic.empty()) throw std::invalid_argument("McapWriter::addChannel: topic must not be empty");
  if (channels_.size() >= 0xFFFF) throw std::invalid_argument("McapWriter::addChannel: more than 65535 channels");
  McapChannel c;
  // Ids start at 1 although 0 is legal: some tools treat channel 0 specially.
  c.id = static_cast<std::uint16_t>(channels_.size() + 1);
  c.schema_id = schema_id;
  c.topic = topic;
  c.message_encoding = message_encoding;
  c.metadata = metadata;
  channels_.push_back(std::move(c));
  channel_in_file_.push_back(false);
  stats_.channel_message_counts[channels_.back().id] = 0;
  return channels_.back().id;
}

void McapWriter::write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                       std::uint64_t publish_time_ns, const std::string& data) {
  write(channel_id, sequence, log_time_ns, publish_time_ns, asBytes(data));
}

void McapWriter::write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                       std::uint64_t publish_time_ns, std::span<const std::uint8_t> data) {
  if (file_ == nullptr) throw std::logic_error("McapWriter::write after close()");
  if (channel_id == 0 || channel_id > channels_.size()) {
    throw std::invalid_argument("McapWriter::write: channel_id = " + std::to_string(channel_id) +
                                " not in [1, " + std::to_string(channels_.size()) + "]");
  }
  if (chunk_messages_ > 0) {
    const bool too_long_log = log_time_ns >= chunk_start_ns_ &&
                              log_time_ns - chunk_start_ns_ >= params_.chunk_duration_ns;
    bool too_long_wall = false;
    if (params_.chunk_wall_time_s > 0.0) {
      const std::chrono::duration<double> open_s = std::chrono::steady_clock::now() - chunk_opened_wall_;
      too_long_wall = open_s.count() >= params_.chunk_wall_time_s;
    }
    if (too_long_log || too_long_wall) commitChunk();
  }
  if (chunk_records_.empty()) chunk_opened_wall_ = std::chrono::steady_clock::now();
  ensureChannelWritten(channel_id);

  ByteWriter w(chunk_records_);
  const std::uint64_t record_offset = w.size();
  w.u8(op(McapOpcode::kMessage));
  w.u64(2 + 4 + 8 + 8 + data.size());
  w.u16(channel_id);
  w.u32(sequence);
  w.u64(log_time_ns);
  w.u64(publish_time_ns);
  w.raw(data.data(), data.size());

  auto& index = chunk_index_[channel_id];
  index.push_back(log_time_ns);
  index.push_back(record_offset);
  if (chunk_messages_ == 0) {
    chunk_start_ns_ = chunk_end_ns_ = log_time_ns;
  } else {
    chunk_start_ns_ = std::min(chunk_start_ns_, log_time_ns);
    chunk_end_ns_ = std::max(chunk_end_ns_, log_time_ns);
  }
  ++chunk_messages_;

  if (stats_.message_count == 0) {
    stats_.message_start_time_ns = stats_.message_end_time_ns = log_time_ns;
  } else {
    stats_.message_start_time_ns = std::min(stats_.message_start_time_ns, log_time_ns);
    stats_.message_end_time_ns = std::max(stats_.message_end_time_ns, log_time_ns);
  }
  ++stats_.message_count;
  ++stats_.channel_message_counts[channel_id];

  if (chunk_records_.size() >= params_.chunk_size_bytes) commitChunk();
}

void McapWriter::ensureChannelWritten(std::uint16_t channel_id) {
  if (channel_in_file_[channel_id - 1]) return;
  ByteWriter w(chunk_records_);
  const McapChannel& c = channels_[channel_id - 1];
  if (c.schema_id != 0 && !schema_in_file_[c.schema_id - 1]) {
    appendSchema(w, schemas_[c.schema_id - 1]);
    schema_in_file_[c.schema_id - 1] = true;
  }
  appendChannel(w, c);
  channel_in_file_[channel_id - 1] = true;
}

void McapWriter::writeToFile(std::span<const std::uint8_t> bytes) {
  if (bytes.empty()) return;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    throw std::runtime_error("McapWriter: write failed at offset " + std::to_string(offset_));
  }
  offset_ += bytes.size();
}

void McapWriter::writeData(std::span<const std::uint8_t> bytes) {
  writeToFile(bytes);
  if (params_.compute_crcs) data_crc_ = crc32Update(data_crc_, bytes);
}

void McapWriter::writeData(std::span<const std::uint8_t> bytes, std::uint32_t bytes_crc) {
  writeToFile(bytes);
  if (params_.compute_crcs) data_crc_ = crc32Combine(data_crc_, bytes_crc, bytes.size());
}

void McapWriter::commitChunk() {
  if (chunk_records_.empty()) return;
  const std::uint32_t records_crc = params_.compute_crcs ? crc32(chunk_records_) : 0u;
  const std::uint64_t start = offset_;
  const std::uint64_t records_size = chunk_records_.size();
  const std::uint64_t content_len = 8 + 8 + 8 + 4 + 4 + 0 /* compression "" */ + 8 + records_size;

  scratch_.clear();
  ByteWriter w(scratch_);
  w.u8(op(McapOpcode::kChunk));
  w.u64(content_len);
  w.u64(chunk_messages_ > 0 ? chunk_start_ns_ : 0);
  w.u64(chunk_messages_ > 0 ? chunk_end_ns_ : 0);
  w.u64(records_size);
  w.u32(records_crc);
  w.str("");
  w.u64(records_size);
  writeData(scratch_);
  writeData(chunk_records_, records_crc);
  const std::uint64_t chunk_length = offset_ - start;

  McapChunkIndex ci;
  ci.message_start_time_ns = chunk_messages_ > 0 ? chunk_start_ns_ : 0;
  ci.message_end_time_ns = chunk_messages_ > 0 ? chunk_end_ns_ : 0;
  ci.chunk_start_offset = start;
  ci.chunk_length = chunk_length;
  ci.compression = "";
  ci.compressed_size = records_size;
  ci.uncompressed_size = records_size;

  scratch_.clear();
  for (const auto& [channel_id, pairs] : chunk_index_) {
    if (pairs.empty()) continue;
    ci.message_index_offsets[channel_id] = offset_ + scratch_.size();
    const auto at = w.beginRecord(op(McapOpcode::kMessageIndex));
    w.u16(channel_id);
    w.u32(static_cast<std::uint32_t>(pairs.size() * 8));  // Array byte length: 16 per tuple
    for (std::uint64_t v : pairs) w.u64(v);
    w.endRecord(at);
  }
  ci.message_index_length = scratch_.size();
  writeData(scratch_);
  // The crash-safety promise: once a chunk is closed it is handed to the kernel.
  if (std::fflush(file_) != 0) throw std::runtime_error("McapWriter: fflush failed");

  // Kept as the record bytes (about 170 bytes a chunk), and every 64 KiB moved to a temporary
  // file: a 30-minute run has about 7,000 chunks, and an index in memory grew the logger by
  // 1.5 MiB (docs/NOTES.md, soak).
  ByteWriter index_writer(chunk_index_records_);
  appendChunkIndex(index_writer, ci);
  if (chunk_index_records_.size() >= kIndexSpillBytes) spillIndex();
  if (params_.keep_chunk_list) written_chunks_.push_back({start, chunk_length, chunk_messages_});
  ++stats_.chunk_count;

  chunk_records_.clear();
  for (auto& [id, pairs] : chunk_index_) pairs.clear();
  chunk_messages_ = 0;
  chunk_start_ns_ = chunk_end_ns_ = 0;
}

void McapWriter::spillIndex() {
  if (index_spill_ == nullptr) {
    index_spill_ = std::tmpfile();
    if (index_spill_ == nullptr) throw std::runtime_error("McapWriter: cannot create a temporary file for the chunk index");
  }
  const auto n = chunk_index_records_.size();
  if (std::fwrite(chunk_index_records_.data(), 1, n, index_spill_) != n) {
    throw std::runtime_error("McapWriter: writing the chunk index to its temporary file failed");
  }
  index_spilled_bytes_ += n;
  chunk_index_records_.clear();
}

void McapWriter::flush() {
  if (file_ == nullptr) return;
  commitChunk();
  if (std::fflush(file_) != 0) throw std::runtime_error("McapWriter: fflush failed");
}

void McapWriter::close() {
  if (file_ == nullptr) return;
  commitChunk();

  scratch_.clear();
  ByteWriter w(scratch_);
  {
    const auto at = w.beginRecord(op(McapOpcode::kDataEnd));
    w.u32(params_.compute_crcs ? data_crc_ : 0u);
    w.endRecord(at);
  }
  writeToFile(scratch_);

  // Summary section, grouped by opcode; offsets are absolute file positions.
  const std::uint64_t summary_start = offset_;
  scratch_.clear();
  struct Group {
    McapOpcode opcode;
    std::uint64_t start, length;
  };
  std::vector<Group> groups;
  auto group = [&](McapOpcode opcode, auto&& emit) {
    const std::uint64_t before = scratch_.size();
    emit();
    if (scratch_.size() > before) groups.push_back({opcode, summary_start + before, scratch_.size() - before});
  };
  group(McapOpcode::kSchema, [&] {
    for (const auto& s : schemas_) appendSchema(w, s);
  });
  group(McapOpcode::kChannel, [&] {
    for (const auto& c : channels_) appendChannel(w, c);
  });
  stats_.schema_count = static_cast<std::uint16_t>(schemas_.size());
  stats_.channel_count = static_cast<std::uint32_t>(channels_.size());
  group(McapOpcode::kStatistics, [&] { appendStatistics(w, stats_); });
  // The chunk index: the spilled records, then the newest; streamed to the file behind the
  // groups above, the summary CRC running over all of it.
  const std::uint64_t index_bytes = index_spilled_bytes_ + chunk_index_records_.size();
  if (index_bytes > 0) groups.push_back({McapOpcode::kChunkIndex, summary_start + scratch_.size(), index_bytes});
  std::uint32_t summary_crc = 0;
  const auto summaryBytes = [&](std::span<const std::uint8_t> bytes) {
    writeToFile(bytes);
    if (params_.compute_crcs) summary_crc = crc32Update(summary_crc, bytes);
  };
  summaryBytes(scratch_);
  if (index_spill_ != nullptr) readBack(index_spill_, index_spilled_bytes_, summaryBytes);
  summaryBytes(chunk_index_records_);
  const std::uint64_t summary_offset_start = offset_;
  scratch_.clear();
  for (const auto& g : groups) {
    const auto at = w.beginRecord(op(McapOpcode::kSummaryOffset));
    w.u8(op(g.opcode));
    w.u64(g.start);
    w.u64(g.length);
    w.endRecord(at);
  }
  // Footer: the summary CRC covers the summary start through the footer's offset fields.
  w.u8(op(McapOpcode::kFooter));
  w.u64(8 + 8 + 4);
  w.u64(summary_start);
  w.u64(summary_offset_start);
  if (params_.compute_crcs) summary_crc = crc32Update(summary_crc, scratch_);
  w.u32(summary_crc);
  w.raw(kMcapMagic, sizeof kMcapMagic);
  writeToFile(scratch_);

  if (index_spill_ != nullptr) std::fclose(std::exchange(index_spill_, nullptr));
  std::FILE* f = std::exchange(file_, nullptr);
  const bool flushed = std::fflush(f) == 0;
  const bool closed = std::fclose(f) == 0;
  if (!flushed || !closed) throw std::runtime_error("McapWriter: closing the file failed");
}

}  // namespace rovercosim::logger
