#pragma once
// The wait for the next tick of a LAN race's loop (the server's, the headless client's), ENet
// served meanwhile. ENet's own wait is in whole milliseconds, and a tick is 4.17 ms: the loops
// asked it for the rounded-down milliseconds left, so the last fraction of every tick was a
// wait of 0 ms asked again and again, a spin of up to a millisecond a tick in each of the nine
// threads of an 8-client race. On 2 shared cores that is CPU the other threads of the race, and
// the machine's other work, did not get. Now the fraction is slept, after one look at ENet.

#include <chrono>
#include <cstdint>
#include <thread>

namespace redline::net {

/// Calls `service(ms)` (ENet's service with a wait of at most `ms`) until `now()` (s) reaches
/// `due_s` or `going()` turns false.
template <class Now, class Service, class Going>
void serveUntil(double due_s, Now now, Service service, Going going) {
  for (double t = now(); t < due_s && going(); t = now()) {
    const double left_ms = (due_s - t) * 1000;
    if (left_ms >= 1) {
      service(static_cast<std::uint32_t>(left_ms));
    } else {
      service(0);
      std::this_thread::sleep_for(std::chrono::duration<double>(due_s - t));
    }
  }
}

}  // namespace redline::net
