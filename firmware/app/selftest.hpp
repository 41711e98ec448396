// Firmware self-test: fixed-point arithmetic, trig, sqrt and a 3x3 LDLT solve
// checked against results computed on the host at build time
// (host/tools/gen_selftest_vectors.cpp). Runs unchanged on the host (SIL HAL)
// and on the board; reports one line per check group over the HAL link.
#pragma once

namespace tauq::app {

struct SelftestResult {
    unsigned passed = 0;
    unsigned failed = 0;
};

SelftestResult run_selftest();

}  // namespace tauq::app
