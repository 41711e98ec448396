#include "host/runner/qemu_process.hpp"

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <fcntl.h>
#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

namespace tauq::runner {
namespace {

// Live QEMU pids, for the signal handler (fixed slots: no allocation there).
constexpr int kSlots = 8;
std::atomic<int> g_pids[kSlots];

void remember(int pid) {
    for (std::atomic<int>& p : g_pids) {
        int expected = 0;
        if (p.compare_exchange_strong(expected, pid)) return;
    }
}
void forget(int pid) {
    for (std::atomic<int>& p : g_pids) {
        int expected = pid;
        if (p.compare_exchange_strong(expected, 0)) return;
    }
}

std::string errno_text() { return std::strerror(errno); }

}  // namespace

void QemuProcess::kill_all_from_signal() {
    for (std::atomic<int>& p : g_pids) {
        const int pid = p.load();
        if (pid > 0) ::kill(pid, SIGKILL);
    }
}

QemuProcess::QemuProcess(const QemuOptions& o) {
    char tmpl[] = "/tmp/tauq-pil-XXXXXX";
    if (mkdtemp(tmpl) == nullptr) throw std::runtime_error("cannot create a temporary directory: " + errno_text());
    dir_ = tmpl;
    const std::string sock = dir_ + "/uart0.sock";
    const std::string log = dir_ + "/qemu.log";

    std::vector<std::string> args = {o.qemu, "-M", o.machine, "-nographic", "-semihosting-config",
                                     "enable=on,target=native"};
    if (o.pty) {
        // One thread for the CPU and the I/O: the UART takes one byte at a time, and
        // every byte would otherwise cost two wake-ups across QEMU's threads.
        // Halted (-S) until run_guest() says "cont" on the monitor's socket.
        args.insert(args.end(), {"-accel", "tcg,thread=single", "-serial", "pty", "-S", "-monitor",
                                 "unix:" + dir_ + "/monitor.sock,server=on,wait=off"});
    } else {
        listen_fd_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
        if (listen_fd_ < 0) throw std::runtime_error("socket: " + errno_text());
        sockaddr_un addr{};
        addr.sun_family = AF_UNIX;
        std::strncpy(addr.sun_path, sock.c_str(), sizeof addr.sun_path - 1);
        if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 || ::listen(listen_fd_, 1) != 0)
            throw std::runtime_error("cannot listen on " + sock + ": " + errno_text());
        args.insert(args.end(), {"-monitor", "none", "-icount", "shift=" + std::to_string(o.icount_shift), "-chardev",
                                 "socket,id=u0,path=" + sock, "-serial", "chardev:u0"});
    }
    args.insert(args.end(), {"-kernel", o.image});
    if (o.gdb) args.insert(args.end(), {"-s", "-S"});
    for (const std::string& a : args) command_line_ += (command_line_.empty() ? "" : " ") + a;

    const int parent = static_cast<int>(::getpid());
    const int pid = ::fork();
    if (pid < 0) throw std::runtime_error("fork: " + errno_text());
    if (pid == 0) {
        // Child: dies with the host; stdin from /dev/null, output to the log.
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (::getppid() != parent) ::_exit(127);
        const int in = ::open("/dev/null", O_RDONLY);
        const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (in < 0 || out < 0) ::_exit(127);
        ::dup2(in, 0);
        ::dup2(out, 1);
        ::dup2(out, 2);
        if (o.fifo_priority > 0) {
            sched_param sp{};
            sp.sched_priority = o.fifo_priority;
            (void)::sched_setscheduler(0, SCHED_FIFO, &sp);
        }
        std::vector<char*> argv;
        for (std::string& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        ::execvp(argv[0], argv.data());
        const char msg[] = "tauq pil: cannot execute QEMU\n";
        (void)!::write(2, msg, sizeof msg - 1);
        ::_exit(127);
    }
    pid_ = pid;
    remember(pid);

    if (o.pty) {
        // QEMU names the pty on its output: "char device redirected to /dev/pts/N (label serial0)".
        const auto give_up = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.connect_timeout_s);
        const std::string marker = "redirected to ";
        while (pty_.empty()) {
            const std::string said = log_tail();
            const std::size_t at = said.find(marker);
            const std::size_t end = at == std::string::npos ? at : said.find(' ', at + marker.size());
            if (end != std::string::npos) {
                pty_ = said.substr(at + marker.size(), end - at - marker.size());
                break;
            }
            int status = 0;
            if (::waitpid(pid_, &status, WNOHANG) == pid_ || std::chrono::steady_clock::now() > give_up) {
                const std::string why = log_tail();
                stop();
                throw std::runtime_error("QEMU did not open its UART's pty within " +
                                         std::to_string(o.connect_timeout_s) + " s\n  command: " + command_line_ +
                                         "\n  QEMU said: " + why);
            }
            ::usleep(2000);
        }
        return;
    }
    pollfd p{listen_fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(o.connect_timeout_s * 1000));
    if (ready <= 0) {
        stop();
        throw std::runtime_error("QEMU did not connect its UART within " + std::to_string(o.connect_timeout_s) +
                                 " s\n  command: " + command_line_ + "\n  QEMU said: " + log_tail());
    }
    fd_ = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
    if (fd_ < 0) {
        stop();
        throw std::runtime_error("accept: " + errno_text());
    }
    if (o.wait_ready_byte) {
        uint8_t byte = 0xFF;
        std::size_t n = 0;
        try {
            n = read(&byte, 1, o.ready_timeout_s);
        } catch (const std::runtime_error&) {
            stop();
            throw;
        }
        if (n != 1 || byte != 0x00) {
            stop();
            throw std::runtime_error(std::string(n != 1 ? "no" : "a wrong") + " ready byte (0x00) from the image within " +
                                     std::to_string(o.ready_timeout_s) + " s\n  command: " + command_line_ +
                                     "\n  QEMU said: " + log_tail());
        }
    }
}

QemuProcess::~QemuProcess() {
    stop();
    std::remove((dir_ + "/uart0.sock").c_str());
    std::remove((dir_ + "/monitor.sock").c_str());
    std::remove((dir_ + "/qemu.log").c_str());
    ::rmdir(dir_.c_str());
}

void QemuProcess::stop() {
    if (fd_ >= 0) ::close(fd_), fd_ = -1;
    if (listen_fd_ >= 0) ::close(listen_fd_), listen_fd_ = -1;
    if (pid_ > 0) {
        ::kill(pid_, SIGKILL);
        int status = 0;
        while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
        }
        forget(pid_);
        pid_ = -1;
    }
}

void QemuProcess::run_guest() {
    const std::string path = dir_ + "/monitor.sock";
    const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd < 0) throw std::runtime_error("socket: " + errno_text());
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    std::strncpy(addr.sun_path, path.c_str(), sizeof addr.sun_path - 1);
    // QEMU makes its chardevs together: the pty is named, the monitor listens.
    const bool connected = ::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
    const char cont[] = "cont\n";
    const bool sent = connected && ::send(fd, cont, sizeof cont - 1, MSG_NOSIGNAL) == static_cast<ssize_t>(sizeof cont - 1);
    const std::string why = errno_text();
    if (sent) {
        // The monitor prints its banner and prompt, then a prompt again once
        // the command has run: read until the second one (or 1 s), then hang up.
        char buf[256];
        pollfd p{fd, POLLIN, 0};
        std::string said;
        const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(1);
        const auto prompts = [&said] {
            int n = 0;
            for (std::size_t at = said.find("(qemu)"); at != std::string::npos; at = said.find("(qemu)", at + 1)) ++n;
            return n;
        };
        while (prompts() < 2 && std::chrono::steady_clock::now() < give_up &&
               ::poll(&p, 1, 100) > 0) {
            const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
            if (n <= 0) break;
            said.append(buf, static_cast<std::size_t>(n));
        }
    }
    ::close(fd);
    if (!sent)
        throw std::runtime_error("cannot start the guest through QEMU's monitor " + path + ": " + why +
                                 "\n  command: " + command_line_ + "\n  QEMU said: " + log_tail());
}

void QemuProcess::pause() {
    if (pid_ > 0) ::kill(pid_, SIGSTOP);
}

void QemuProcess::resume() {
    if (pid_ > 0) ::kill(pid_, SIGCONT);
}

void QemuProcess::write(const uint8_t* data, std::size_t len) {
    while (len > 0) {
        const ssize_t n = ::send(fd_, data, len, MSG_NOSIGNAL);
        if (n < 0) {
            if (errno == EINTR) continue;
            throw std::runtime_error("writing to QEMU's UART: " + errno_text() + "\n  QEMU said: " + log_tail());
        }
        data += n;
        len -= static_cast<std::size_t>(n);
    }
}

std::size_t QemuProcess::read(uint8_t* buf, std::size_t cap, double timeout_s) {
    pollfd p{fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(timeout_s * 1000));
    if (ready < 0 && errno != EINTR) throw std::runtime_error("poll: " + errno_text());
    if (ready <= 0) return 0;
    const ssize_t n = ::recv(fd_, buf, cap, 0);
    if (n < 0) throw std::runtime_error("reading QEMU's UART: " + errno_text());
    if (n == 0) throw std::runtime_error("QEMU closed the UART (it exited)\n  QEMU said: " + log_tail());
    return static_cast<std::size_t>(n);
}

std::string QemuProcess::log_tail() const {
    std::ifstream in(dir_ + "/qemu.log");
    std::stringstream ss;
    ss << in.rdbuf();
    std::string s = ss.str();
    if (s.size() > 2000) s = "..." + s.substr(s.size() - 2000);
    return s.empty() ? "(nothing)" : s;
}

}  // namespace tauq::runner
