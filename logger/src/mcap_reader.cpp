// Sequential, truncation-tolerant MCAP reader. It never seeks to the footer: a recording cut by
// a crash has none, and reading forward is what tells us where the last complete record ends.
#include "rovercosim/logger/mcap_reader.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "mcap_bytes.hpp"

namespace rovercosim::logger {
namespace {

using detail::ByteReader;
using Bytes = std::span<const std::uint8_t>;

constexpr std::uint64_t kRecordPrefix = 9;  // opcode (1) + content length (8)

bool parseSchema(Bytes body, McapSchema& s) {
  ByteReader r(body);
  return r.u16(s.id) && r.str(s.name) && r.str(s.encoding) && r.str(s.data);
}

bool parseChannel(Bytes body, McapChannel& c) {
  ByteReader r(body);
  return r.u16(c.id) && r.u16(c.schema_id) && r.str(c.topic) && r.str(c.message_encoding) &&
         r.strMap(c.metadata);
}

bool parseMessage(Bytes body, McapMessage& m) {
  ByteReader r(body);
  Bytes data;
  if (!(r.u16(m.channel_id) && r.u32(m.sequence) && r.u64(m.log_time_ns) && r.u64(m.publish_time_ns))) {
    return false;
  }
  r.bytes(r.remaining(), data);  // the payload is the rest of the record
  m.data.assign(reinterpret_cast<const char*>(data.data()), data.size());
  return true;
}

bool parseStatistics(Bytes body, McapStatistics& s) {
  ByteReader r(body);
  return r.u64(s.message_count) && r.u16(s.schema_count) && r.u32(s.channel_count) &&
         r.u32(s.attachment_count) && r.u32(s.metadata_count) && r.u32(s.chunk_count) &&
         r.u64(s.message_start_time_ns) && r.u64(s.message_end_time_ns) &&
         r.u16u64Map(s.channel_message_counts);
}

bool parseChunkIndex(Bytes body, McapChunkIndex& c) {
  ByteReader r(body);
  return r.u64(c.message_start_time_ns) && r.u64(c.message_end_time_ns) && r.u64(c.chunk_start_offset) &&
         r.u64(c.chunk_length) && r.u16u64Map(c.message_index_offsets) && r.u64(c.message_index_length) &&
         r.str(c.compression) && r.u64(c.compressed_size) && r.u64(c.uncompressed_size);
}

/// Splits `bytes` into records; calls f(opcode, body, offset) until f returns false or a
/// record is incomplete. Returns the offset just past the last record handed to f.
template <typename F>
std::uint64_t forEachRecord(Bytes bytes, std::uint64_t start, F&& f) {
  std::uint64_t pos = start;
  while (bytes.size() - pos >= kRecordPrefix) {
    ByteReader r(bytes.subspan(pos, kRecordPrefix));
    std::uint8_t opcode = 0;
    std::uint64_t len = 0;
    r.u8(opcode);
    r.u64(len);
    if (len > bytes.size() - pos - kRecordPrefix) break;  // cut inside this record
    if (!f(opcode, bytes.subspan(pos + kRecordPrefix, len), pos)) return pos;
    pos += kRecordPrefix + len;
  }
  return pos;
}

class Parser {
 public:
  explicit Parser(Bytes bytes) : bytes_(bytes) {}

  McapReadResult run() {
    McapReadResult res;
    const std::uint64_t n = std::min<std::uint64_t>(bytes_.size(), sizeof kMcapMagic);
    if (n > 0 && std::memcmp(bytes_.data(), kMcapMagic, n) != 0) {
      throw std::invalid_argument("readMcap: bytes do not start with the MCAP magic");
    }
    if (bytes_.size() < sizeof kMcapMagic) {
      res.truncated = true;
      res.stop_offset = 0;
      res.problems.push_back("file shorter than the magic");
      return res;
    }
    const std::uint64_t stop = forEachRecord(bytes_, sizeof kMcapMagic, [&](std::uint8_t opcode, Bytes body, std::uint64_t at) {
      return handleTop(res, opcode, body, at);
    });
    if (footer_ok_) {
      res.truncated = false;
      res.stop_offset = footer_end_;
      if (footer_end_ != bytes_.size()) res.problems.push_back("bytes after the closing magic");
    } else {
      res.truncated = true;
      res.stop_offset = failed_at_ ? *failed_at_ : stop;
      if (!failed_at_) res.problems.push_back("file ends without footer at offset " + std::to_string(stop));
    }
    return res;
  }

 private:
  // One record of the data or summary section, at offset `at`: false stops the walk (at the
  // footer, or at a record that does not parse).
  bool handleTop(McapReadResult& res, std::uint8_t opcode, Bytes body, std::uint64_t at) {
    switch (static_cast<McapOpcode>(opcode)) {
      case McapOpcode::kHeader: {
        ByteReader r(body);
        if (!(r.str(res.header.profile) && r.str(res.header.library))) return fail(res, at, "malformed Header");
        return true;
      }
      case McapOpcode::kSchema:
      case McapOpcode::kChannel:
      case McapOpcode::kMessage:
        if (!handleInner(res, opcode, body, in_summary_)) return fail(res, at, "malformed record");
        return true;
      case McapOpcode::kChunk:
        handleChunk(res, body, at);
        return true;
      case McapOpcode::kDataEnd: {
        ByteReader r(body);
        std::uint32_t crc = 0;
        if (!r.u32(crc)) return fail(res, at, "malformed Data End");
        res.data_end_found = true;
        in_summary_ = true;
        if (crc != 0 && crc != crc32(bytes_.subspan(0, at))) {
          res.data_crc_ok = false;
          res.problems.push_back("data section CRC mismatch");
        }
        return true;
      }
      case McapOpcode::kStatistics: {
        McapStatistics s;
        if (!parseStatistics(body, s)) return fail(res, at, "malformed Statistics");
        res.statistics = std::move(s);
        return true;
      }
      case McapOpcode::kChunkIndex: {
        McapChunkIndex c;
        if (!parseChunkIndex(body, c)) return fail(res, at, "malformed Chunk Index");
        res.chunk_indexes.push_back(std::move(c));
        return true;
      }
      case McapOpcode::kFooter:
        handleFooter(res, body, at);
        return false;  // the footer is the last record
      default:
        return true;  // MessageIndex, SummaryOffset, attachments, metadata, extensions
    }
  }

  // The footer: checks the closing magic and the summary CRC.
  void handleFooter(McapReadResult& res, Bytes body, std::uint64_t at) {
    ByteReader r(body);
    std::uint64_t summary_start = 0, summary_offset_start = 0;
    std::uint32_t crc = 0;
    if (!(r.u64(summary_start) && r.u64(summary_offset_start) && r.u32(crc))) {
      fail(res, at, "malformed Footer");
      return;
    }
    const std::uint64_t end = at + kRecordPrefix + body.size();
    if (bytes_.size() - end < sizeof kMcapMagic ||
        std::memcmp(bytes_.data() + end, kMcapMagic, sizeof kMcapMagic) != 0) {
      fail(res, at, "footer not followed by the closing magic");
      return;
    }
    if (crc != 0 && summary_start != 0 && summary_start <= at) {
      // Covers the summary (+ summary offsets) and the footer up to its CRC field.
      const std::uint32_t actual = crc32(bytes_.subspan(summary_start, at + kRecordPrefix + 16 - summary_start));
      if (actual != crc) {
        res.summary_crc_ok = false;
        res.problems.push_back("summary CRC mismatch");
      }
    }
    footer_ok_ = true;
    footer_end_ = end + sizeof kMcapMagic;
  }

  bool fail(McapReadResult& res, std::uint64_t at, const std::string& what) {
    failed_at_ = at;
    res.problems.push_back(what + " at offset " + std::to_string(at));
    return false;
  }

  // Schema / Channel / Message, at top level or inside a chunk. Summary copies of schemas and
  // channels are duplicates; the first occurrence wins.
  static bool handleInner(McapReadResult& res, std::uint8_t opcode, Bytes body, bool in_summary) {
    switch (static_cast<McapOpcode>(opcode)) {
      case McapOpcode::kSchema: {
        McapSchema s;
        if (!parseSchema(body, s)) return false;
        if (s.id != 0) res.schemas.try_emplace(s.id, std::move(s));  // id 0 is invalid: ignore
        return true;
      }
      case McapOpcode::kChannel: {
        McapChannel c;
        if (!parseChannel(body, c)) return false;
        res.channels.try_emplace(c.id, std::move(c));
        return true;
      }
      case McapOpcode::kMessage: {
        if (in_summary) return true;  // not allowed there; ignore rather than fail
        McapMessage m;
        if (!parseMessage(body, m)) return false;
        res.messages.push_back(std::move(m));
        return true;
      }
      default:
        return true;
    }
  }

  // A complete chunk is accepted whole or dropped whole: CRC first, then every inner record
  // must parse, so a damaged chunk never contributes half its messages.
  void handleChunk(McapReadResult& res, Bytes body, std::uint64_t at) {
    ByteReader r(body);
    std::uint64_t t0 = 0, t1 = 0, usize = 0, rlen = 0;
    std::uint32_t crc = 0;
    std::string compression;
    Bytes records;
    if (!(r.u64(t0) && r.u64(t1) && r.u64(usize) && r.u32(crc) && r.str(compression) && r.u64(rlen) &&
          r.bytes(rlen, records))) {
      dropChunk(res, at, "malformed Chunk");
      return;
    }
    if (!compression.empty()) {
      dropChunk(res, at, "unsupported chunk compression '" + compression + "'");
      return;
    }
    if (usize != records.size()) {
      dropChunk(res, at, "chunk uncompressed_size does not match its records");
      return;
    }
    if (crc != 0 && crc32(records) != crc) {
      dropChunk(res, at, "chunk CRC mismatch");
      return;
    }
    // Parse straight into the result (no per-chunk copy) and roll back if the chunk is bad.
    const std::size_t messages_before = res.messages.size();
    std::vector<std::uint16_t> schema_ids, channel_ids;  // ids of records seen in this chunk
    bool ok = true;
    const std::uint64_t end = forEachRecord(records, 0, [&](std::uint8_t opcode, Bytes rb, std::uint64_t) {
      std::uint16_t id = 0;
      if (rb.size() >= 2) id = static_cast<std::uint16_t>(rb[0] | (rb[1] << 8));  // both start with id
      // Remember only ids this chunk introduces; earlier copies must survive a rollback.
      if (opcode == static_cast<std::uint8_t>(McapOpcode::kSchema) && !res.schemas.count(id)) schema_ids.push_back(id);
      if (opcode == static_cast<std::uint8_t>(McapOpcode::kChannel) && !res.channels.count(id)) channel_ids.push_back(id);
      ok = handleInner(res, opcode, rb, false);
      return ok;
    });
    if (!ok || end != records.size()) {
      // Undo: drop this chunk's messages and the schemas/channels it introduced.
      res.messages.resize(messages_before);
      for (std::uint16_t id : schema_ids) res.schemas.erase(id);
      for (std::uint16_t id : channel_ids) res.channels.erase(id);
      dropChunk(res, at, "malformed record inside chunk");
      return;
    }
    ++res.chunk_count;
  }

  static void dropChunk(McapReadResult& res, std::uint64_t at, const std::string& why) {
    res.corrupt_chunk_offsets.push_back(at);
    res.problems.push_back(why + " (chunk at offset " + std::to_string(at) + ")");
  }

  Bytes bytes_;
  std::optional<std::uint64_t> failed_at_;
  std::uint64_t footer_end_ = 0;
  bool footer_ok_ = false;   // the footer and its closing magic were read
  bool in_summary_ = false;  // past Data End: the summary section
};

}  // namespace

McapReadResult readMcap(std::span<const std::uint8_t> bytes) { return Parser(bytes).run(); }

McapReadResult readMcapFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw std::runtime_error("readMcapFile: cannot open '" + path + "'");
  // Size first, then one read: a file still being written may grow meanwhile; we read the
  // prefix that existed, which is exactly the "cut at any byte" case.
  const auto size = static_cast<std::size_t>(in.tellg());
  std::vector<std::uint8_t> bytes(size);
  in.seekg(0);
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  return readMcap(bytes);
}

}  // namespace rovercosim::logger
