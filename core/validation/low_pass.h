#pragma once
// A zero-phase low-pass filter of a uniformly sampled series: what the marker reference
// (marker_reference.h) puts its fitted poses through, the usual treatment of optical marker
// data in biomechanics.
//
// A second-order Butterworth run forwards and then backwards: no phase shift, a fourth-order
// roll-off, and unit gain at rest. `cutoff_hz` is the -3 dB frequency of that double pass: each
// pass's bilinear design is -3 dB at cutoff_hz / 0.802 in the warped frequency (Winter's
// correction, since (sqrt(2) - 1)^(1/4) = 0.802).
//
// Each run of consecutive finite samples is filtered on its own, so a gap is never bridged
// and stays a gap. At the ends of a run the series is extended by its odd reflection (a
// continued trend) and the filter starts at rest on the first extended value, so a run's ends
// are not pulled towards zero.
//
// Pure function, safe on any thread. Errors: std::invalid_argument.

#include <Eigen/Core>

namespace puttkin::validation {

/// The highest cutoff, as a fraction of the sample rate, that lowPassZeroPhase accepts: the
/// pre-warped design stays well away from the Nyquist frequency.
inline constexpr double kMaxLowPassCutoffPerRate = 0.4;

/// `series` (uniformly sampled at rate_hz) through the zero-phase low-pass at cutoff_hz (the
/// -3 dB frequency of the double pass). NaN samples stay NaN, and each run of finite samples
/// between them is filtered separately; a run of one sample is returned unchanged. Throws
/// std::invalid_argument unless rate_hz is positive and finite and 0 < cutoff_hz <
/// kMaxLowPassCutoffPerRate x rate_hz.
Eigen::VectorXd lowPassZeroPhase(const Eigen::VectorXd& series, double cutoff_hz, double rate_hz);

}  // namespace puttkin::validation
