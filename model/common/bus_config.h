// SPDX-License-Identifier: MIT
// A bus's width, clock, address phase and largest burst: its transfer time.
#ifndef RV_MODEL_COMMON_BUS_CONFIG_H
#define RV_MODEL_COMMON_BUS_CONFIG_H

#include <cstdint>

#include <systemc>

namespace rv {

// Latency of a bus: a transaction of n bytes takes (address_cycles + ceil(n / width_bytes))
// clock periods, as a burst on a PCI-like bus does.
struct bus_config {
    unsigned width_bytes = 4;        // 32-bit
    double clock_hz = 33.0e6;        // 33 MHz: 132 MB/s peak
    unsigned address_cycles = 1;     // address phase per transaction
    unsigned max_burst_bytes = 4096; // the host bridge splits larger block transfers

    uint64_t period_ps() const { return static_cast<uint64_t>(1.0e12 / clock_hz + 0.5); }
    sc_core::sc_time transfer_time(uint64_t bytes) const
    {
        uint64_t beats = (bytes + width_bytes - 1) / width_bytes;
        return sc_core::sc_time(static_cast<double>((address_cycles + beats) * period_ps()),
                                sc_core::SC_PS);
    }
    void validate(const char* who) const;
};

} // namespace rv

#endif
