// Runs independent jobs on a few threads. Each job writes only its own outputs, so the
// results do not depend on the number of threads or their timing.
#pragma once

#include <functional>

namespace handtrack::eval {

// Calls job(i) for i in [0, count) on `threads` threads (0 = hardware concurrency) and
// rethrows the first exception a job threw, after all have finished. A thread that finds
// no job left while others still run calls `help`, when given, until they have finished;
// `help` returns false when there was nothing to do, and the thread then waits 100 µs.
void RunParallel(int count, int threads, const std::function<void(int)>& job,
                 const std::function<bool()>& help = {});

}  // namespace handtrack::eval
