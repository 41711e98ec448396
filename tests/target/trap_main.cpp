// A deliberately failing image: a failed Eigen assertion must end the QEMU
// run with a fault report and a non-zero status, never hang or pass.
#include "fx/eigen.hpp"
#include "tauq/hal/hal.hpp"

int main() {
    tauq::hal::init();
    Eigen::Matrix<tauq::fx::q16, 3, 1> v = Eigen::Matrix<tauq::fx::q16, 3, 1>::Zero();
    volatile int index = 5;  // out of range: Eigen's bounds assertion fires
    v(index) = tauq::fx::q16(1);
    tauq::hal::exit(0);
}
