#pragma once
// Progress and cooperative cancellation for long computations in core (optimisation, batch
// runs, calibration). The caller owns a CancelToken and may request a stop from any thread;
// the computation polls it between units of work that each take well under 100 ms, and then
// returns what it has with a "cancelled" status instead of throwing its work away.

#include <algorithm>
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

/// One progress report: what runs now and how much of the whole computation is done, so that
/// a progress bar over it never restarts or rescales between its stages.
struct RunProgress {
  std::string stage;      ///< what is running, e.g. "proposed"
  double fraction = 0.0;  ///< of the whole computation, in [0, 1], never decreasing
  /// For people, when the stage is an optimiser: its evaluation (or iteration) count within
  /// the stage, the objective and the largest constraint violation at its last point (in the
  /// units of the pipeline's report; 0 when feasible or unconstrained). 0 otherwise.
  int evaluation = 0;
  double objective = 0.0;
  double maxViolation = 0.0;
};

/// Called on the computing thread; keep it short (a GUI posts the value to its own thread).
using RunProgressCallback = std::function<void(const RunProgress&)>;

/// What a long computation is given to report and to stop. Both members may be empty/null.
struct RunControl {
  RunProgressCallback progress;
  const CancelToken* cancel = nullptr;

  bool cancelRequested() const { return cancel != nullptr && cancel->cancelRequested(); }
  void report(const RunProgress& value) const {
    if (progress) progress(value);
  }
  /// The control of one part of this computation, the part spanning fractions [begin, end]
  /// of the whole (0 <= begin <= end <= 1): the part reports its own fraction in [0, 1] (values
  /// outside are clipped), the caller receives it mapped into [begin, end]. Same cancel token.
  RunControl part(double begin, double end) const {
    RunControl inner;
    inner.cancel = cancel;
    if (progress) {
      inner.progress = [whole = progress, begin, end](const RunProgress& value) {
        RunProgress mapped = value;
        // Exactly `end` at 1 and never above it: the next part starts there.
        mapped.fraction =
            value.fraction >= 1.0
                ? end
                : std::min(end, begin + (end - begin) * std::max(value.fraction, 0.0));
        whole(mapped);
      };
    }
    return inner;
  }
  /// This control for a stage named `stage`: every report through it carries that name,
  /// whatever its sender set, so that the work inside need not know what it is called.
  RunControl named(std::string stage) const {
    RunControl inner;
    inner.cancel = cancel;
    if (progress) {
      inner.progress = [whole = progress, stage = std::move(stage)](const RunProgress& value) {
        RunProgress renamed = value;
        renamed.stage = stage;
        whole(renamed);
      };
    }
    return inner;
  }
};

}  // namespace puttkin
