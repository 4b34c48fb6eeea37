// Access to the counting global allocator defined in net_test.cc (librl test binary only).
#pragma once

namespace stormer::rl {

// Number of global operator new calls so far in this process.
long AllocationCount();

}  // namespace stormer::rl
