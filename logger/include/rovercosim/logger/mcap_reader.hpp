// Sequential MCAP reader that tolerates a file cut at any byte (a crashed recording): it reads
// records from the start, never needs the footer, and keeps everything up to the last complete
// record (a chunk counts only when complete and its CRC matches).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rovercosim/logger/mcap_format.hpp"

namespace rovercosim::logger {

/// Everything readMcap() recovered from a file, plus what went wrong.
struct McapReadResult {
  McapHeader header;                              ///< Header record (empty if cut before it)
  std::map<std::uint16_t, McapSchema> schemas;    ///< schemas by id (data + summary sections)
  std::map<std::uint16_t, McapChannel> channels;  ///< channels by id (data + summary sections)
  std::vector<McapMessage> messages;              ///< messages in file order
  std::optional<McapStatistics> statistics;       ///< Statistics record from the summary
  std::vector<McapChunkIndex> chunk_indexes;      ///< Chunk Index records from the summary
  std::uint64_t chunk_count = 0;                  ///< complete, valid chunks read

  /// True when the file does not end in a valid Footer + magic (cut or damaged).
  bool truncated = false;
  /// Offset where reading stopped [bytes]: start of the first incomplete/undecodable record,
  /// or the file size when the file is complete.
  std::uint64_t stop_offset = 0;

  bool data_end_found = false;    ///< a Data End record was read
  bool data_crc_ok = true;        ///< Data End CRC matched (or was 0 / absent)
  bool summary_crc_ok = true;     ///< Footer summary CRC matched (or was 0 / absent)
  std::vector<std::uint64_t> corrupt_chunk_offsets;  ///< chunks dropped: CRC/format error
  std::vector<std::string> problems;                 ///< human-readable notes, one per issue
};

/// Reads an MCAP file from memory; see McapReadResult. Throws std::invalid_argument only when
/// the bytes present contradict the MCAP magic (not an MCAP file).
McapReadResult readMcap(std::span<const std::uint8_t> bytes);

/// Reads the MCAP file at `path`; throws std::runtime_error if it cannot be opened.
McapReadResult readMcapFile(const std::string& path);

}  // namespace rovercosim::logger
