// SPDX-License-Identifier: MIT
// A device for the driver's device-level tests, reached through either HAL port: the platform
// in this process (rv_vp_hal), or the standalone runner in its own process through the socket
// HAL (revolver vp --listen, revolver_socket_hal.h). The tests are the same for both.
#ifndef RV_TESTS_SUPPORT_DEVICE_PORT_H
#define RV_TESTS_SUPPORT_DEVICE_PORT_H

#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "revolver/revolver_socket_hal.h"
#include "revolver/revolver_vp.h"
#include "support/vp_runner.h"

namespace rv::test {

enum class port_kind { in_process, runner };

inline std::ostream& operator<<(std::ostream& os, port_kind k)
{
    return os << (k == port_kind::in_process ? "InProcess" : "Runner");
}

class device_port {
public:
    explicit device_port(port_kind kind, uint32_t nodes = 512) : m_kind(kind)
    {
        char error[256] = "";
        if (kind == port_kind::in_process) {
            rv_vp_config c;
            rv_vp_config_default(&c);
            c.nodes = nodes;
            m_vp = rv_vp_create(&c, error, sizeof error);
            if (m_vp == nullptr) throw std::runtime_error(error);
            m_hal = rv_vp_hal(m_vp);
        } else {
            m_runner = std::make_unique<vp_runner>(std::vector<std::string>{
                "--nodes", std::to_string(nodes), "--report", "report.json"});
            if (rv_socket_hal_connect(m_runner->address().c_str(), &m_socket, error,
                                      sizeof error) != 0)
                throw std::runtime_error(error);
            m_hal = rv_socket_hal_port(m_socket);
        }
    }
    ~device_port()
    {
        rv_socket_hal_close(m_socket);
        rv_vp_destroy(m_vp);
    }
    device_port(const device_port&) = delete;
    device_port& operator=(const device_port&) = delete;

    const rv_hal* hal() const { return m_hal; }
    port_kind kind() const { return m_kind; }
    vp_runner* runner() { return m_runner.get(); }
    rv_vp* vp() { return m_vp; } // in process only
    rv_socket_hal* socket() { return m_socket; }

private:
    port_kind m_kind;
    rv_vp* m_vp = nullptr;
    std::unique_ptr<vp_runner> m_runner;
    rv_socket_hal* m_socket = nullptr;
    const rv_hal* m_hal = nullptr;
};

} // namespace rv::test

#endif
