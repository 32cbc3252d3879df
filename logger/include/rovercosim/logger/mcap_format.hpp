// MCAP container format (https://mcap.dev/spec, major version 0): record opcodes, the
// record types this library reads and writes, and the CRC32 the spec uses.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace rovercosim::logger {

/// The 8 magic bytes that start and end every MCAP file ("\x89MCAP0\r\n").
inline constexpr std::uint8_t kMcapMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

/// Record opcodes from the MCAP specification.
enum class McapOpcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

/// Header record: profile (e.g. "" or "x-rovercosim") and free-form writer library name.
struct McapHeader {
  std::string profile;  ///< profile string, may be empty
  std::string library;  ///< writer identification
};

/// Schema record: how message bytes of a channel are to be decoded.
struct McapSchema {
  std::uint16_t id = 0;   ///< unique non-zero id within the file
  std::string name;       ///< e.g. full protobuf message name "pkg.Type"
  std::string encoding;   ///< schema encoding, e.g. "protobuf"
  std::string data;       ///< schema bytes (serialized FileDescriptorSet for protobuf)
};

/// Channel record: one stream of messages on a topic.
struct McapChannel {
  std::uint16_t id = 0;                         ///< unique id within the file
  std::uint16_t schema_id = 0;                  ///< 0 = no schema
  std::string topic;                            ///< topic name
  std::string message_encoding;                 ///< e.g. "protobuf"
  std::map<std::string, std::string> metadata;  ///< free key/value pairs
};

/// Message record: one timestamped payload on a channel.
struct McapMessage {
  std::uint16_t channel_id = 0;     ///< channel the message belongs to
  std::uint32_t sequence = 0;       ///< publisher/recorder sequence counter
  std::uint64_t log_time_ns = 0;    ///< time the message was recorded [ns]
  std::uint64_t publish_time_ns = 0;///< time the message was published [ns]
  std::string data;                 ///< encoded payload bytes
};

/// Statistics record (summary section).
struct McapStatistics {
  std::uint64_t message_count = 0;       ///< number of Message records
  std::uint16_t schema_count = 0;        ///< number of distinct non-zero schema ids
  std::uint32_t channel_count = 0;       ///< number of distinct channel ids
  std::uint32_t attachment_count = 0;    ///< number of Attachment records
  std::uint32_t metadata_count = 0;      ///< number of Metadata records
  std::uint32_t chunk_count = 0;         ///< number of Chunk records
  std::uint64_t message_start_time_ns = 0;  ///< earliest log time [ns], 0 if no messages
  std::uint64_t message_end_time_ns = 0;    ///< latest log time [ns], 0 if no messages
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;  ///< channel id -> count
};

/// Chunk Index record: where a chunk and its message indexes sit in the file.
struct McapChunkIndex {
  std::uint64_t message_start_time_ns = 0;  ///< earliest log time in the chunk [ns]
  std::uint64_t message_end_time_ns = 0;    ///< latest log time in the chunk [ns]
  std::uint64_t chunk_start_offset = 0;     ///< file offset of the chunk record [bytes]
  std::uint64_t chunk_length = 0;           ///< chunk record length incl. opcode+length [bytes]
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;  ///< channel -> file offset
  std::uint64_t message_index_length = 0;   ///< total length of the message indexes [bytes]
  std::string compression;                  ///< "" = uncompressed
  std::uint64_t compressed_size = 0;        ///< size of the chunk records field [bytes]
  std::uint64_t uncompressed_size = 0;      ///< uncompressed size of the records [bytes]
};

/// Continues a CRC32 (IEEE 802.3, reflected, as zlib) over `bytes`; start with crc = 0.
std::uint32_t crc32Update(std::uint32_t crc, std::span<const std::uint8_t> bytes);

/// CRC32 of `bytes` (the checksum the MCAP spec uses for chunks, data and summary).
inline std::uint32_t crc32(std::span<const std::uint8_t> bytes) { return crc32Update(0, bytes); }

/// CRC32 of A followed by B from crc32(A), crc32(B) and B's length, in O(log length): the writer
/// CRCs a chunk's records once and derives the data-section CRC from it.
std::uint32_t crc32Combine(std::uint32_t crc_a, std::uint32_t crc_b, std::uint64_t length_b);

}  // namespace rovercosim::logger
