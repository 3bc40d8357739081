// SPDX-License-Identifier: MIT
// The pipeline links' payload (s.4.1, Fig. 2): a generic payload whose ray batch travels as a TLM
// extension (no data bytes), and the helpers every stage uses to send one and to check the
// answer of the hop after it.
#ifndef RV_MODEL_COMMON_RAY_LINK_H
#define RV_MODEL_COMMON_RAY_LINK_H

#include <cstdint>

#include <tlm>

#include "kernels/ray_batch.h"

namespace rv {

// The batch a link transaction carries. The initiator owns the batch; the extension only points
// at it for the transaction's lifetime.
class ray_batch_extension : public tlm::tlm_extension<ray_batch_extension> {
public:
    explicit ray_batch_extension(ray_batch* batch = nullptr) : m_batch(batch) {}
    tlm::tlm_extension_base* clone() const override { return new ray_batch_extension(m_batch); }
    void copy_from(const tlm::tlm_extension_base& other) override
    {
        m_batch = static_cast<const ray_batch_extension&>(other).m_batch;
    }
    ray_batch* batch() const { return m_batch; }

private:
    ray_batch* m_batch;
};

// The batch of a link transaction, or null when it carries none (a wrong initiator).
inline ray_batch* batch_of(tlm::tlm_generic_payload& gp)
{
    ray_batch_extension* ext = nullptr;
    gp.get_extension(ext);
    return ext != nullptr ? ext->batch() : nullptr;
}

// The bytes a link transaction's payload carries (its ray count).
constexpr uint64_t k_link_payload_bytes = 4;

// Sends `batch` over `socket` as one write; returns the next hop's response.
template <class Socket>
tlm::tlm_response_status send_batch(Socket& socket, ray_batch& batch, sc_core::sc_time& delay)
{
    ray_batch_extension ext(&batch);
    // The base protocol wants data (IEEE 1666-2011, 14.13-14.15): the payload's one data word
    // is the batch's ray count, little-endian; the rays themselves travel in the extension.
    const auto rays = static_cast<uint32_t>(batch.rays.size());
    unsigned char count[4] = {
        static_cast<unsigned char>(rays), static_cast<unsigned char>(rays >> 8),
        static_cast<unsigned char>(rays >> 16), static_cast<unsigned char>(rays >> 24)};
    tlm::tlm_generic_payload gp;
    gp.set_command(tlm::TLM_WRITE_COMMAND);
    gp.set_address(0);
    gp.set_data_ptr(count);
    gp.set_data_length(sizeof count);
    gp.set_streaming_width(sizeof count);
    gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    gp.set_extension(&ext);
    socket->b_transport(gp, delay);
    gp.clear_extension(&ext);
    return gp.get_response_status();
}

} // namespace rv

#endif
