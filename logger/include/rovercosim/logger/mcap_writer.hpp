// Crash-safe MCAP writer: messages go into uncompressed chunks; every closed chunk is written
// and fflush'd at once, so a killed process loses at most the chunk that was still open.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "rovercosim/logger/mcap_format.hpp"

namespace rovercosim::logger {

/// Constant writer settings; validated by McapWriter's constructor.
struct McapWriterParams {
  /// Close the open chunk once its records reach this size [bytes]; 1 KiB .. 1 GiB.
  std::uint64_t chunk_size_bytes = 1024 * 1024;
  /// Close the open chunk once a message's log time is this far past the chunk's first one
  /// [ns]; 1 us .. 1 h.
  std::uint64_t chunk_duration_ns = 500'000'000;
  /// Close the open chunk once it has been open this long in wall-clock time [s], so the crash
  /// loss stays bounded when simulation time runs slower than real time; 0 disables; 0 .. 3600.
  double chunk_wall_time_s = 0.5;
  /// Compute CRC32 of chunks, data section and summary (false writes 0 = "not available").
  bool compute_crcs = true;
  /// Keep the list of committed chunks (writtenChunks(), for tests and tools): 24 bytes a
  /// chunk for the writer's life, so off by default.
  bool keep_chunk_list = false;

  /// Throws std::invalid_argument naming the first field out of range.
  void validate() const;
};

/// Offsets of one chunk the writer has committed to the file (for tests and tools).
struct McapWrittenChunk {
  std::uint64_t start_offset = 0;   ///< file offset of the chunk record [bytes]
  std::uint64_t length_bytes = 0;   ///< chunk record length incl. opcode + length [bytes]
  std::uint64_t message_count = 0;  ///< messages inside the chunk
};

/// Writes one MCAP file: header at construction, chunks as messages arrive, summary at close().
/// Not thread-safe: one thread (the logger's seam) calls it.
class McapWriter {
 public:
  /// Creates/truncates `path` and writes magic + Header; throws std::runtime_error on I/O error.
  explicit McapWriter(const std::string& path, std::string profile = "",
                      std::string library = "rovercosim", McapWriterParams params = {});
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;
  /// Closes the file (writing the summary) if close() was not called; errors are swallowed.
  ~McapWriter();

  /// Registers a schema (encoding e.g. "protobuf", data = serialized FileDescriptorSet); returns
  /// its id (1, 2, ...). The record is written into the chunk of its channel's first message.
  std::uint16_t addSchema(const std::string& name, const std::string& encoding,
                          const std::string& data);

  /// Registers a channel on an existing schema (0 = none); returns its id (1, 2, ...).
  std::uint16_t addChannel(std::uint16_t schema_id, const std::string& topic,
                           const std::string& message_encoding = "protobuf",
                           const std::map<std::string, std::string>& metadata = {});

  /// Appends a message [log/publish times in ns] to the open chunk; may commit the chunk.
  void write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
             std::uint64_t publish_time_ns, std::span<const std::uint8_t> data);
  /// Same as above for a payload held in a std::string (e.g. SerializeAsString()).
  void write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
             std::uint64_t publish_time_ns, const std::string& data);

  /// Commits the open chunk (if any) to the file and fflush'es it.
  void flush();

  /// Commits the open chunk, writes DataEnd, summary (schemas, channels, statistics, chunk
  /// indexes), summary offsets, footer and magic, and closes the file. Idempotent.
  void close();

  /// Bytes written to the file so far [bytes] (committed chunks only, not the open one).
  std::uint64_t bytesWritten() const { return offset_; }
  /// Chunks committed so far, in file order.
  /// The chunks committed so far, when McapWriterParams::keep_chunk_list (else empty).
  const std::vector<McapWrittenChunk>& writtenChunks() const { return written_chunks_; }
  /// Statistics of everything written so far (committed or in the open chunk).
  const McapStatistics& statistics() const { return stats_; }

 private:
  void writeToFile(std::span<const std::uint8_t> bytes);
  /// writeToFile, and the bytes join the data-section CRC.
  void writeData(std::span<const std::uint8_t> bytes);
  /// Same, for bytes whose CRC is known (a chunk's records): combined, not recomputed.
  void writeData(std::span<const std::uint8_t> bytes, std::uint32_t bytes_crc);
  void commitChunk();
  /// Moves chunk_index_records_ to the spill file.
  void spillIndex();
  void ensureChannelWritten(std::uint16_t channel_id);

  McapWriterParams params_;
  std::FILE* file_ = nullptr;
  std::uint64_t offset_ = 0;          // bytes written to the file
  std::uint32_t data_crc_ = 0;        // running CRC of the data section
  std::vector<McapSchema> schemas_;   // index = id - 1
  std::vector<McapChannel> channels_; // index = id - 1
  std::vector<bool> schema_in_file_;  // schema record already emitted in data section
  std::vector<bool> channel_in_file_; // channel record already emitted in data section
  McapStatistics stats_;
  /// The summary's ChunkIndex records, serialised: the newest here, the older ones (every
  /// kIndexSpillBytes) in a temporary file, so a long recording's index costs no memory.
  std::vector<std::uint8_t> chunk_index_records_;
  std::FILE* index_spill_ = nullptr;
  std::uint64_t index_spilled_bytes_ = 0;
  std::vector<McapWrittenChunk> written_chunks_;

  // Open chunk (workspace, reused between chunks).
  std::vector<std::uint8_t> chunk_records_;
  std::map<std::uint16_t, std::vector<std::uint64_t>> chunk_index_;  // channel -> (t, off)...
  std::uint64_t chunk_start_ns_ = 0;
  std::uint64_t chunk_end_ns_ = 0;
  std::uint64_t chunk_messages_ = 0;
  std::chrono::steady_clock::time_point chunk_opened_wall_{};
  std::vector<std::uint8_t> scratch_;
};

}  // namespace rovercosim::logger
