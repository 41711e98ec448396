// The SIL transport: the firmware's control loop (app/control_loop.hpp, the
// code the target image runs) in this process, in any scalar, behind an
// in-memory byte pipe. The SIL HAL is bound to a lockstep mailbox (the one
// the MPS2 HAL uses), so the firmware reads the SENSOR frame's sample and
// its torques leave in ACTUATOR, exactly as on the board; the session
// (session.hpp) drives the plant. write() runs the loop until it has
// answered every whole frame it received; read() hands back its answers.
// One transport binds the SIL HAL at a time.
#pragma once

// Before any Eigen header: the firmware's Eigen configuration.
#include "fx/eigen.hpp"
#include "app/control_loop.hpp"
#include "app/lockstep_board.hpp"
#include "app/robot_id.hpp"
#include "model/params_convert.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "host/runner/mailbox_backend.hpp"
#include "host/runner/transport.hpp"
#include "sil/sil.hpp"

namespace tauq::runner {

template <typename S, int N>
class MemoryTransport final : public Transport {
public:
    MemoryTransport(const model::ChainParams<double, N>& robot, const std::string& robot_name, uint32_t rate_hz)
        : params_(model::convert_params<S>(robot, [](double v) { return to_s(v); })),
          mailbox_(N),
          board_{mailbox_.box},
          loop_(params_, app::robot_id(robot_name.c_str()), endpoint_, board_) {
        hal::sil::bind(&mailbox_);
        hal::sil::bind_link(&pipe_);
        hal::sil::set_tick_hz(rate_hz);
    }
    ~MemoryTransport() override {
        hal::sil::bind(nullptr);
        hal::sil::bind_link(nullptr);
    }
    MemoryTransport(const MemoryTransport&) = delete;
    MemoryTransport& operator=(const MemoryTransport&) = delete;

    void write(const uint8_t* data, std::size_t len) override {
        pipe_.to_firmware.insert(pipe_.to_firmware.end(), data, data + len);
        while (loop_.poll()) {
        }
    }
    std::size_t read(uint8_t* buf, std::size_t cap, double) override { return pipe_.to_host_read(buf, cap); }
    std::string describe() const override { return "the firmware in this process (SIL)"; }

private:
    static S to_s(double v) {
        if constexpr (fx::kIsFixed<S>) {
            return S::from_double(v);
        } else {
            return static_cast<S>(v);
        }
    }

    // Bytes not yet read are [*_head, end): emptied (capacity kept) once read
    // to the end, so a run reuses the same storage every tick.
    struct Pipe final : hal::sil::Link {
        std::vector<uint8_t> to_firmware, to_host;
        std::size_t firmware_head = 0, host_head = 0;
        std::size_t read(uint8_t* buf, std::size_t cap) override {  // the firmware's link_read
            return take(to_firmware, firmware_head, buf, cap);
        }
        std::size_t write(const uint8_t* data, std::size_t len) override {  // the firmware's link_write
            to_host.insert(to_host.end(), data, data + len);
            return len;
        }
        std::size_t to_host_read(uint8_t* buf, std::size_t cap) { return take(to_host, host_head, buf, cap); }
        static std::size_t take(std::vector<uint8_t>& v, std::size_t& head, uint8_t* buf, std::size_t cap) {
            const std::size_t n = std::min(cap, v.size() - head);
            std::memcpy(buf, v.data() + head, n);
            head += n;
            if (head == v.size()) {
                v.clear();
                head = 0;
            }
            return n;
        }
    };

    const model::ChainParams<S, N> params_;
    MailboxBackend mailbox_;
    app::LockstepBoard board_;
    Pipe pipe_;
    proto::Endpoint endpoint_;
    app::ControlLoop<S, N, app::LockstepBoard> loop_;
};

}  // namespace tauq::runner
