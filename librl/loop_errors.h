// Exceptions thrown inside an OpenMP loop body: an exception that leaves the body of a parallel
// region ends the program (std::terminate), so bodies catch everything into a LoopErrors and the
// caller rethrows after the region. The error of the lowest index is kept, so that which one is
// reported does not depend on the thread count or the schedule.
#pragma once

#include <cstdint>
#include <exception>
#include <limits>
#include <mutex>

namespace stormer::rl {

class LoopErrors {
 public:
  /// Records the exception being handled (call inside a catch) as that of iteration `index`.
  void Capture(int64_t index) noexcept {
    std::lock_guard<std::mutex> lock(mutex_);
    if (index < index_) {
      index_ = index;
      error_ = std::current_exception();
    }
  }
  /// Rethrows the recorded exception, if any (after the parallel region).
  void Rethrow() const {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  std::mutex mutex_;
  int64_t index_ = std::numeric_limits<int64_t>::max();
  std::exception_ptr error_;
};

}  // namespace stormer::rl
