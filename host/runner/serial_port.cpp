#include "host/runner/serial_port.hpp"

#include "host/runner/monotonic_clock.hpp"

#include <cerrno>
#include <cstring>
#include <ctime>
#include <stdexcept>
#include <utility>

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

namespace tauq::runner {
namespace {

std::string errno_text() { return std::strerror(errno); }

// The termios speed constant of a baud rate (0 if it has none).
speed_t speed_constant(uint32_t baud) {
    switch (baud) {
        case 9600: return B9600;
        case 19200: return B19200;
        case 38400: return B38400;
        case 57600: return B57600;
        case 115200: return B115200;
        case 230400: return B230400;
        case 460800: return B460800;
        case 500000: return B500000;
        case 921600: return B921600;
        case 1000000: return B1000000;
        case 1500000: return B1500000;
        case 2000000: return B2000000;
        case 3000000: return B3000000;
        case 4000000: return B4000000;
        default: return 0;
    }
}

}  // namespace

SerialPort::SerialPort(std::string device, uint32_t baud, bool pace)
    : device_(std::move(device)), baud_(baud), pace_(pace) {
    if (speed_constant(baud) == 0)
        throw std::runtime_error("--baud " + std::to_string(baud) +
                                 ": not a termios rate (9600, 19200, 38400, 57600, 115200, 230400, 460800, 500000, "
                                 "921600, 1000000, 1500000, 2000000, 3000000, 4000000)");
    open_device();
}

SerialPort::~SerialPort() { cut(); }

void SerialPort::open_device() {
    fd_ = ::open(device_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd_ < 0) throw std::runtime_error("cannot open " + device_ + ": " + errno_text());
    termios t{};
    if (::tcgetattr(fd_, &t) != 0) {
        const std::string e = errno_text();
        cut();
        throw std::runtime_error(device_ + " is not a serial device (tcgetattr: " + e + ")");
    }
    ::cfmakeraw(&t);
    t.c_cflag |= CLOCAL | CREAD;
    t.c_cflag &= ~(CSTOPB | PARENB | CRTSCTS);
    t.c_cc[VMIN] = 0;
    t.c_cc[VTIME] = 0;
    ::cfsetispeed(&t, speed_constant(baud_));
    ::cfsetospeed(&t, speed_constant(baud_));
    if (::tcsetattr(fd_, TCSANOW, &t) != 0) {
        const std::string e = errno_text();
        cut();
        throw std::runtime_error("cannot set " + device_ + " raw at " + std::to_string(baud_) + " baud: " + e);
    }
    ::tcflush(fd_, TCIOFLUSH);
}

void SerialPort::cut() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    out_.clear();  // bytes not yet written go with the cable
}

void SerialPort::reconnect() {
    if (fd_ < 0) open_device();
}

std::string SerialPort::describe() const {
    return "serial port " + device_ + " at " + std::to_string(baud_) + " baud" + (pace_ ? " (host-paced)" : "");
}

void SerialPort::pace(std::size_t len) {
    if (!pace_) return;
    // 8N1: 10 bit times a byte.
    const int64_t frame_ns = static_cast<int64_t>(len) * 10 * 1'000'000'000 / baud_;
    const int64_t now = monotonic_ns();
    const int64_t start = wire_free_ns_ > now ? wire_free_ns_ : now;
    wire_free_ns_ = start + frame_ns;
    if (wire_free_ns_ > now) sleep_until_ns(wire_free_ns_);
}

bool SerialPort::try_write(const uint8_t* data, std::size_t len) {
    if (fd_ < 0 || out_.size() + len > kQueueBytes) return false;  // cut, or the device is not taking bytes
    pace(len);
    out_.insert(out_.end(), data, data + len);
    flush();
    return true;
}

void SerialPort::flush() {
    while (fd_ >= 0 && !out_.empty()) {
        const ssize_t n = ::write(fd_, out_.data(), out_.size());
        if (n < 0) {
            if (errno == EINTR) continue;
            if (errno == EAGAIN) return;  // the rest goes out from read(), while the other side's bytes come in
            throw std::runtime_error("writing to " + device_ + ": " + errno_text() + " (the other end closed it)");
        }
        out_.erase(out_.begin(), out_.begin() + n);
    }
}

void SerialPort::write(const uint8_t* data, std::size_t len) {
    if (fd_ < 0) throw std::runtime_error("writing to " + device_ + ": the link is cut");
    pace(len);
    out_.insert(out_.end(), data, data + len);
    const int64_t give_up = monotonic_ns() + 1'000'000'000;
    for (flush(); !out_.empty(); flush()) {
        if (monotonic_ns() > give_up) throw std::runtime_error("writing to " + device_ + ": no room for 1 s");
        pollfd p{fd_, POLLOUT, 0};
        ::poll(&p, 1, 10);
    }
}

std::size_t SerialPort::read(uint8_t* buf, std::size_t cap, double timeout_s) {
    const int64_t until = monotonic_ns() + (timeout_s > 0 ? static_cast<int64_t>(timeout_s * 1e9) : 0);
    if (fd_ < 0) {
        sleep_until_ns(until);
        return 0;
    }
    for (;;) {
        flush();
        const int64_t left = until - monotonic_ns();
        if (left <= 0) return 0;
        pollfd p{fd_, static_cast<short>(POLLIN | (out_.empty() ? 0 : POLLOUT)), 0};
        const timespec t = to_timespec(left);
        const int ready = ::ppoll(&p, 1, &t, nullptr);
        if (ready < 0 && errno != EINTR) throw std::runtime_error("poll " + device_ + ": " + errno_text());
        if (ready <= 0) continue;
        if ((p.revents & POLLIN) == 0) {
            if ((p.revents & (POLLHUP | POLLERR)) != 0) throw std::runtime_error(device_ + ": the other end hung up");
            continue;  // room to write: flushed at the top
        }
        const ssize_t n = ::read(fd_, buf, cap);
        if (n < 0) {
            if (errno == EAGAIN || errno == EINTR) continue;
            throw std::runtime_error("reading " + device_ + ": " + errno_text() + " (the other end closed it)");
        }
        return static_cast<std::size_t>(n);
    }
}

}  // namespace tauq::runner
