// Entry point of the self-test image; the same file links with hal/sil on the
// host and with hal/mps2-an385 on the board.
#include "app/selftest.hpp"
#include "tauq/hal/hal.hpp"

int main() {
    tauq::hal::init();
    const tauq::app::SelftestResult r = tauq::app::run_selftest();
    tauq::hal::exit(r.failed == 0 ? 0 : 1);
}
