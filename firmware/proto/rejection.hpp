// The reply to a frame the endpoint refused (RxEvent::kRejected), so that
// no command goes unanswered: a NACK carrying the refusal's error code.
// Commands are stop-and-wait (the host has at most one outstanding), so the
// NACK answers it even when the refused frame's own sequence number cannot
// be trusted (COBS error, truncated, bad CRC): then it names the number the
// endpoint expected next.
#pragma once

#include <cstdint>

#include "proto/endpoint.hpp"
#include "proto/messages.hpp"

namespace tauq::proto {

// `refused` is the message the endpoint filled in with its kRejected event.
inline void nack_rejected(const Endpoint& ep, const Message& refused, Message* reply) {
    reply->type = MsgType::kNack;
    reply->nack.acked_seq = ep.rx_seq_valid() ? refused.seq : static_cast<uint16_t>(ep.rx_seq().last() + 1u);
    reply->nack.error = static_cast<uint8_t>(ep.rx_error());
}

}  // namespace tauq::proto
