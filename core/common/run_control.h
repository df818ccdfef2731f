#pragma once
// Progress and cooperative cancellation for long computations in core (optimisation, batch
// runs, calibration). The caller owns a CancelToken and may request a stop from any thread;
// the computation polls it between units of work that each take well under 100 ms, and then
// returns what it has with a "cancelled" status instead of throwing its work away.

#include <atomic>
#include <functional>
#include <string>

namespace puttkin {

/// Set from any thread, read by the computation. Not copyable: share it by reference.
class CancelToken {
 public:
  CancelToken() = default;
  CancelToken(const CancelToken&) = delete;
  CancelToken& operator=(const CancelToken&) = delete;

  void requestCancel() { cancelled_.store(true, std::memory_order_relaxed); }
  bool cancelRequested() const { return cancelled_.load(std::memory_order_relaxed); }
  void reset() { cancelled_.store(false, std::memory_order_relaxed); }

 private:
  std::atomic<bool> cancelled_{false};
};

/// One report of an optimiser: evaluation count so far, objective and largest constraint
/// violation at the last evaluated point (in the units of the pipeline's report; 0 when
/// feasible or unconstrained).
struct OptimiserProgress {
  std::string stage;  ///< what is running, e.g. "proposed"
  int evaluation = 0;
  int maxEvaluations = 0;
  double objective = 0.0;
  double maxViolation = 0.0;
};

/// Called on the computing thread; keep it short (a GUI posts the value to its own thread).
using OptimiserProgressCallback = std::function<void(const OptimiserProgress&)>;

/// What a long computation is given to report and to stop. Both members may be empty/null.
struct RunControl {
  OptimiserProgressCallback progress;
  const CancelToken* cancel = nullptr;

  bool cancelRequested() const { return cancel != nullptr && cancel->cancelRequested(); }
  void report(const OptimiserProgress& value) const {
    if (progress) progress(value);
  }
};

}  // namespace puttkin
