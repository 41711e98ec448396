// A deliberately hanging image: with the watchdog armed, a main loop that
// keeps kicking it runs on; once it stops kicking, the watchdog's NMI must
// cut torque, engage the brake and end the QEMU run with a report
// (tests/target/expect_trap.sh ... watchdog).
#include "cortex-m/lockstep.hpp"
#include "cortex-m/semihosting.hpp"
#include "mps2-an385/watchdog.hpp"
#include "tauq/hal/hal.hpp"

int main() {
    namespace mps2 = tauq::hal::mps2;
    namespace cortex_m = tauq::hal::cortex_m;
    tauq::hal::init();
    cortex_m::lockstep::serve(1);
    tauq::hal::set_brake(false);
    tauq::hal::motors_enable();
    mps2::watchdog::start(mps2::watchdog::kClockHz / 1000u);  // 1 ms
    // Kicked: 20 passes of about a quarter of the timeout each must not fire it.
    for (int pass = 0; pass < 20; ++pass) {
        for (volatile int i = 0; i < 5000; ++i) {
        }
        tauq::hal::watchdog_kick();
    }
    cortex_m::semihosting::write0("kicked 20 times: still running, motors on\n");
    for (;;) {  // hung
    }
}
