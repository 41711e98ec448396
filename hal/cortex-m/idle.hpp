// Sleeping between passes of the main loop: WFI until the next interrupt
// (SysTick, or the link's receive interrupt), so the core does not spin on
// the link. Under QEMU without -icount (HIL) a spinning guest takes a host
// CPU from QEMU's own I/O thread, which hands the UART its bytes one at a
// time. Only the free-running loop sleeps: under -icount (PIL) a sleeping
// core lets virtual time run at the host's pace (the watchdog would see a
// slow host), while a spinning one advances it by instructions.
#pragma once

namespace tauq::hal::cortex_m::idle {

// Sleeps until an interrupt unless work_waiting() (a byte received, a
// period begun). PRIMASK is set around the check: an interrupt that comes
// after it stays pending and ends the WFI at once (WFI wakes on it whatever
// PRIMASK says), so none is slept through.
template <class WorkWaiting>
void wait_unless(WorkWaiting&& work_waiting) {
    __asm volatile("cpsid i" ::: "memory");
    if (!work_waiting()) __asm volatile("wfi" ::: "memory");
    __asm volatile("cpsie i" ::: "memory");
}

}  // namespace tauq::hal::cortex_m::idle
