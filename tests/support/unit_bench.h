// SPDX-License-Identifier: MIT
// The pieces of a unit test bench, in the shape of VCML's model tests: a fresh SystemC kernel per
// test, a test initiator to drive a unit's target sockets (register writes, bursts, debug
// access, ray batches) and a recording target to bind its initiator sockets to (it keeps every
// transaction it sees and answers as the test tells it). Only the unit under test and these are
// built; nothing of the platform.
#ifndef RV_TESTS_SUPPORT_UNIT_BENCH_H
#define RV_TESTS_SUPPORT_UNIT_BENCH_H

#include <algorithm>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include "common/ray_link.h"
#include "common/reg.h"

namespace rv::test {

using sc_core::SC_NS;
using sc_core::SC_PS;
using sc_core::sc_time;
using sc_core::SC_ZERO_TIME;

inline sc_time ns(double v)
{
    return sc_time(v, SC_NS);
}
inline sc_time ps(double v)
{
    return sc_time(v, SC_PS);
}

// A new simulation context (TOOLCHAIN.md): the previous one is left allocated on purpose,
// deleting it crashes SystemC 2.3 at exit.
inline void fresh_kernel()
{
    sc_core::sc_curr_simcontext = new sc_core::sc_simcontext();
    sc_core::sc_default_global_context = sc_core::sc_curr_simcontext;
    sc_core::sc_report_handler::set_actions(sc_core::SC_ID_NO_SC_START_ACTIVITY_,
                                            sc_core::SC_DO_NOTHING);
    tlm::tlm_global_quantum::instance().set(SC_ZERO_TIME); // a singleton across kernels
}

// Base of every unit test: a fresh kernel; modules made with make() stay with their kernel
// (destroying a module tree after simulation is unsafe in SystemC 2.3, so none is destroyed).
class unit_bench : public ::testing::Test {
protected:
    void SetUp() override { fresh_kernel(); }

    template <class T, class... Args>
    static T& make(Args&&... args)
    {
        return *new T(std::forward<Args>(args)...);
    }
    // Ends elaboration (every socket must be bound by now) and runs the processes' start.
    static void elaborate() { sc_core::sc_start(SC_ZERO_TIME); }
    // Runs the simulation for `t` and then whatever is due at the time reached.
    static void run(const sc_time& t)
    {
        sc_core::sc_start(t);
        if (sc_core::sc_pending_activity_at_current_time()) sc_core::sc_start(SC_ZERO_TIME);
    }
    // Runs the delta cycles due now (a signal the test or a host access wrote settles).
    static void settle()
    {
        while (sc_core::sc_pending_activity_at_current_time()) sc_core::sc_start(SC_ZERO_TIME);
    }
};

// Records every value a signal takes (the interrupt line, the frame-done wire), with its time.
template <class T>
class signal_probe : public sc_core::sc_module {
public:
    sc_core::sc_in<T> in;
    std::vector<T> values;
    std::vector<sc_time> times;

    SC_HAS_PROCESS(signal_probe);
    explicit signal_probe(sc_core::sc_module_name name) : sc_module(name), in("in")
    {
        SC_METHOD(changed);
        sensitive << in;
        dont_initialize();
    }

private:
    void changed()
    {
        values.push_back(in.read());
        times.push_back(sc_core::sc_time_stamp());
    }
};

// One transaction a recording_target saw.
struct seen_transaction {
    tlm::tlm_command command = tlm::TLM_IGNORE_COMMAND;
    uint64_t address = 0;
    std::vector<unsigned char> data; // the payload's bytes as they arrived
    sc_time now;                     // the kernel's time at the call
    sc_time delay;                   // the annotated delay as it arrived
    bool debug = false;
    bool had_batch = false;
    ray_batch batch; // a copy of the batch, when the payload carried one

    sc_time at() const { return now + delay; } // the transaction's simulated time
    // Word i of the data (little-endian).
    uint32_t word(size_t i) const { return load_le32(data.data() + 4 * i); }
    size_t words() const { return data.size() / 4; }
};

// A target that records what reaches it and answers `answer`, after adding `latency` to the
// delay. `on_transport` (optional) runs before the answer is set, inside the transaction: it may
// change the payload, answer otherwise or start other transactions, as a next hop would.
class recording_target : public sc_core::sc_module {
public:
    tlm_utils::simple_target_socket<recording_target> socket;
    std::vector<seen_transaction> seen;
    tlm::tlm_response_status answer = tlm::TLM_OK_RESPONSE;
    sc_time latency = SC_ZERO_TIME;
    std::function<void(tlm::tlm_generic_payload&, sc_time&)> on_transport;
    // Reads answer with this byte (the data of a read is not stored).
    unsigned char read_fill = 0;

    explicit recording_target(sc_core::sc_module_name name) : sc_module(name), socket("socket")
    {
        socket.register_b_transport(this, &recording_target::b_transport);
        socket.register_transport_dbg(this, &recording_target::transport_dbg);
    }

    // The transactions that carried a batch, in order.
    std::vector<const seen_transaction*> batches() const
    {
        std::vector<const seen_transaction*> out;
        for (const seen_transaction& s : seen) {
            if (s.had_batch) out.push_back(&s);
        }
        return out;
    }

private:
    seen_transaction record(tlm::tlm_generic_payload& gp, const sc_time& delay, bool debug)
    {
        seen_transaction s;
        s.command = gp.get_command();
        s.address = gp.get_address();
        if (gp.get_data_ptr() != nullptr) {
            s.data.assign(gp.get_data_ptr(), gp.get_data_ptr() + gp.get_data_length());
        }
        s.now = sc_core::sc_time_stamp();
        s.delay = delay;
        s.debug = debug;
        if (const ray_batch* b = batch_of(gp)) {
            s.had_batch = true;
            s.batch = *b;
        }
        return s;
    }
    void b_transport(tlm::tlm_generic_payload& gp, sc_time& delay)
    {
        seen.push_back(record(gp, delay, false));
        gp.set_response_status(answer);
        if (on_transport) on_transport(gp, delay);
        if (gp.get_command() == tlm::TLM_READ_COMMAND && gp.get_data_ptr() != nullptr) {
            std::fill(gp.get_data_ptr(), gp.get_data_ptr() + gp.get_data_length(), read_fill);
        }
        delay += latency;
    }
    unsigned transport_dbg(tlm::tlm_generic_payload& gp)
    {
        seen.push_back(record(gp, SC_ZERO_TIME, true));
        gp.set_response_status(answer);
        return answer == tlm::TLM_OK_RESPONSE ? gp.get_data_length() : 0;
    }
};

// An initiator the test drives from its body (between sc_start calls) or from a hook.
class test_initiator : public sc_core::sc_module {
public:
    tlm_utils::simple_initiator_socket<test_initiator> socket;

    explicit test_initiator(sc_core::sc_module_name name) : sc_module(name), socket("socket") {}

    // A plain generic-payload access; `delay` is the annotated delay, advanced by the target.
    tlm::tlm_response_status access(tlm::tlm_command cmd, uint64_t address, void* data,
                                    unsigned len, sc_time& delay)
    {
        tlm::tlm_generic_payload gp;
        prepare(gp, cmd, address, data, len);
        socket->b_transport(gp, delay);
        return gp.get_response_status();
    }
    tlm::tlm_response_status access(tlm::tlm_command cmd, uint64_t address, void* data,
                                    unsigned len)
    {
        sc_time delay = SC_ZERO_TIME;
        return access(cmd, address, data, len, delay);
    }
    tlm::tlm_response_status write32(uint64_t address, uint32_t value)
    {
        return write32s(address, {value});
    }
    tlm::tlm_response_status write_float(uint64_t address, float value)
    {
        return write32(address, float_to_bits(value));
    }
    // One burst of consecutive words.
    tlm::tlm_response_status write32s(uint64_t address, std::initializer_list<uint32_t> words)
    {
        std::vector<unsigned char> buf(4 * words.size());
        size_t i = 0;
        for (uint32_t w : words) store_le32(buf.data() + 4 * i++, w);
        return access(tlm::TLM_WRITE_COMMAND, address, buf.data(),
                      static_cast<unsigned>(buf.size()));
    }
    tlm::tlm_response_status read32(uint64_t address, uint32_t& value)
    {
        unsigned char b[4] = {0, 0, 0, 0};
        const tlm::tlm_response_status st = access(tlm::TLM_READ_COMMAND, address, b, 4);
        value = load_le32(b);
        return st;
    }
    // The value of a register, or 0xDEADBEEF when the read fails.
    uint32_t read32(uint64_t address)
    {
        uint32_t v = 0;
        return read32(address, v) == tlm::TLM_OK_RESPONSE ? v : 0xDEADBEEFu;
    }
    // transport_dbg: the bytes transferred (0 on an error).
    unsigned debug(tlm::tlm_command cmd, uint64_t address, void* data, unsigned len)
    {
        tlm::tlm_generic_payload gp;
        prepare(gp, cmd, address, data, len);
        return socket->transport_dbg(gp);
    }
    // A link transaction carrying `batch` (ray_link.h): the next hop's answer.
    tlm::tlm_response_status send(ray_batch& batch, sc_time& delay)
    {
        return send_batch(socket, batch, delay);
    }
    tlm::tlm_response_status send(ray_batch& batch)
    {
        sc_time delay = SC_ZERO_TIME;
        return send(batch, delay);
    }
    // A link transaction from a wrong initiator: no batch extension.
    tlm::tlm_response_status send_without_batch()
    {
        tlm::tlm_generic_payload gp;
        prepare(gp, tlm::TLM_WRITE_COMMAND, 0, nullptr, 0);
        sc_time delay = SC_ZERO_TIME;
        socket->b_transport(gp, delay);
        return gp.get_response_status();
    }

private:
    static void prepare(tlm::tlm_generic_payload& gp, tlm::tlm_command cmd, uint64_t address,
                        void* data, unsigned len)
    {
        gp.set_command(cmd);
        gp.set_address(address);
        gp.set_data_ptr(static_cast<unsigned char*>(data));
        gp.set_data_length(len);
        gp.set_streaming_width(len);
        gp.set_byte_enable_ptr(nullptr);
        gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    }
};

// The RGBA floats of a recorded frame-buffer write.
inline std::vector<float> floats_of(const seen_transaction& s)
{
    std::vector<float> out(s.data.size() / 4);
    for (size_t i = 0; i < out.size(); ++i) out[i] = bits_to_float(s.word(i));
    return out;
}

} // namespace rv::test

#endif
