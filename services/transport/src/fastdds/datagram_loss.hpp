// The Fast DDS loss injection's model (private to the transport library): which RTPS datagram a
// lossy network drops, and with which probability.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <iterator>

namespace rovercosim::transport::fastdds {

/// Loss probabilities (%, 0..100) by the RTPS submessages a datagram carries
/// (ROVERCOSIM_FASTDDS_TEST_DROP_*_PCT).
struct LossInjection {
  bool enabled = false;
  std::uint8_t data_pct = 0;       ///< DATA submessages (user data; discovery data is never dropped)
  std::uint8_t data_frag_pct = 0;  ///< DATA_FRAG submessages
  std::uint8_t heartbeat_pct = 0;  ///< HEARTBEAT submessages
  std::uint8_t acknack_pct = 0;    ///< ACKNACK submessages
  std::uint8_t gap_pct = 0;        ///< GAP submessages
  std::uint8_t all_pct = 0;        ///< any datagram
};

/// The probability (%) that the network of `loss` loses this RTPS datagram: the highest of
/// `all_pct` and the percentages of the kinds of submessage it carries. One packet is lost once,
/// however many submessages it carries. (Fast DDS's test transport asks its filters once per
/// submessage and drops the datagram at the first yes: a resend of 40 samples in one datagram
/// was then lost with 1 - 0.8^40 = 99.98 % at "20 %", and a reader missing a few samples in a
/// row never got them again.) Submessage ids and the discovery writers' entity ids: RTPS 2.2,
/// 9.4.5.1 and 9.3.1.3.
inline std::uint8_t datagramLossPercent(const std::uint8_t* datagram, std::size_t size, const LossInjection& loss) {
  constexpr std::size_t kHeader = 20;  // "RTPS", version, vendor id, GUID prefix
  constexpr std::uint8_t kPad = 0x01, kAckNack = 0x06, kHeartbeat = 0x07, kGap = 0x08, kInfoTs = 0x09, kData = 0x15,
                         kDataFrag = 0x16;
  std::uint8_t pct = loss.all_pct;
  if (size < kHeader) return pct;
  std::size_t pos = kHeader;
  while (pos + 4 <= size) {
    const std::uint8_t id = datagram[pos];
    const bool little_endian = (datagram[pos + 1] & 0x01) != 0;
    std::size_t length = little_endian ? (datagram[pos + 2] | (datagram[pos + 3] << 8))
                                       : ((datagram[pos + 2] << 8) | datagram[pos + 3]);
    const std::size_t body = pos + 4;
    // Length 0: the last submessage, running to the end (not PAD, nor INFO_TS "invalidate").
    if (length == 0 && id != kPad && id != kInfoTs) length = size - body;
    if (body + length > size) break;
    switch (id) {
      case kData: {
        // writerId at body + 8: the SPDP writer 000100c2, the SEDP writers 000003c2, 000004c2.
        constexpr std::uint8_t kDiscoveryWriters[3][4] = {{0, 1, 0, 0xc2}, {0, 0, 3, 0xc2}, {0, 0, 4, 0xc2}};
        const std::uint8_t* w = datagram + body + 8;
        const bool discovery = length >= 12 && std::any_of(std::begin(kDiscoveryWriters), std::end(kDiscoveryWriters),
                                                           [w](const auto& id) { return std::equal(id, id + 4, w); });
        if (!discovery) pct = std::max(pct, loss.data_pct);
        break;
      }
      case kDataFrag: pct = std::max(pct, loss.data_frag_pct); break;
      case kHeartbeat: pct = std::max(pct, loss.heartbeat_pct); break;
      case kAckNack: pct = std::max(pct, loss.acknack_pct); break;
      case kGap: pct = std::max(pct, loss.gap_pct); break;
      default: break;
    }
    pos = body + length;
  }
  return pct;
}

}  // namespace rovercosim::transport::fastdds
