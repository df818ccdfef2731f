// The zero-phase low-pass of the marker reference: its gain where the header says, no shift,
// trends kept to the ends of a run, gaps kept and never bridged.

#include <gtest/gtest.h>
#include <Eigen/QR>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/common/units.h"
#include "core/validation/low_pass.h"

namespace puttkin::validation {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRate_hz = 100.0;

Eigen::VectorXd sine(Eigen::Index samples, double frequency_hz, double phase_rad = 0.0) {
  Eigen::VectorXd series(samples);
  for (Eigen::Index k = 0; k < samples; ++k) {
    series[k] = std::sin(2.0 * kPi * frequency_hz * static_cast<double>(k) / kRate_hz + phase_rad);
  }
  return series;
}

// The amplitude of `series` at `frequency_hz` over samples [first, last): the least-squares fit
// of a sine and a cosine, so that a phase shift would show as a cosine part.
struct Fit {
  double sinePart, cosinePart;
};
Fit fitSine(const Eigen::VectorXd& series, double frequency_hz, Eigen::Index first,
            Eigen::Index last) {
  Eigen::MatrixX2d basis(last - first, 2);
  for (Eigen::Index k = first; k < last; ++k) {
    const double angle = 2.0 * kPi * frequency_hz * static_cast<double>(k) / kRate_hz;
    basis.row(k - first) << std::sin(angle), std::cos(angle);
  }
  const Eigen::Vector2d parts =
      basis.colPivHouseholderQr().solve(series.segment(first, last - first));
  return {parts[0], parts[1]};
}

// The double pass's gain as the header states it: 1 / (1 + (tan(pi f / rate) / K)^4) with
// K = tan(pi fc / rate) / (sqrt(2) - 1)^(1/4), so 1 / sqrt(2) at the cutoff.
double designedGain(double frequency_hz, double cutoff_hz) {
  const double k = std::tan(kPi * cutoff_hz / kRate_hz) / std::pow(std::sqrt(2.0) - 1.0, 0.25);
  return 1.0 / (1.0 + std::pow(std::tan(kPi * frequency_hz / kRate_hz) / k, 4.0));
}

TEST(LowPassZeroPhase, IsMinus3DecibelsAtTheCutoffWithoutPhaseShift) {
  constexpr double kCutoff_hz = 12.0;
  EXPECT_NEAR(designedGain(kCutoff_hz, kCutoff_hz), 1.0 / std::sqrt(2.0), 1e-12);
  // Away from the ends (the reflection's few samples), a steady sine: a stroke's 2 Hz, the
  // cutoff, twice the cutoff (fourth order: about 1/14 there in the warped frequency).
  const Eigen::Index samples = 2000, first = 200, last = 1800;
  for (const double frequency_hz : {2.0, kCutoff_hz, 2.0 * kCutoff_hz}) {
    const Fit fit = fitSine(lowPassZeroPhase(sine(samples, frequency_hz), kCutoff_hz, kRate_hz),
                            frequency_hz, first, last);
    EXPECT_NEAR(fit.sinePart, designedGain(frequency_hz, kCutoff_hz), 1e-3) << frequency_hz;
    EXPECT_NEAR(fit.cosinePart, 0.0, 1e-3) << frequency_hz;  // no phase shift
  }
  EXPECT_GT(designedGain(2.0, kCutoff_hz), 0.999);
  EXPECT_LT(designedGain(2.0 * kCutoff_hz, kCutoff_hz), 0.08);
}

TEST(LowPassZeroPhase, KeepsAStraightLineToTheEndsOfTheSeries) {
  // Unit gain at rest and no shift: a ramp is kept, also at both ends, where the odd
  // reflection continues it. What is left is the filter's start-up from rest on the first
  // reflected value, decayed over the reflection's two cutoff periods: 6e-7 of a ramp that
  // rises by 1.
  Eigen::VectorXd ramp(50);
  for (Eigen::Index k = 0; k < ramp.size(); ++k) ramp[k] = 0.3 + 0.02 * static_cast<double>(k);
  const Eigen::VectorXd filtered = lowPassZeroPhase(ramp, 12.0, kRate_hz);
  ASSERT_EQ(filtered.size(), ramp.size());
  EXPECT_LT((filtered - ramp).cwiseAbs().maxCoeff(), 2e-6);
}

TEST(LowPassZeroPhase, FiltersEachRunBetweenGapsOnItsOwn) {
  Eigen::VectorXd series = sine(120, 3.0) + 0.2 * sine(120, 30.0, 1.0);
  series.segment(40, 5).setConstant(kNaN);
  series[90] = kNaN;
  series[92] = kNaN;  // leaves one finite sample between two gaps
  const Eigen::VectorXd filtered = lowPassZeroPhase(series, 10.0, kRate_hz);
  for (Eigen::Index k = 0; k < series.size(); ++k) {
    EXPECT_EQ(std::isnan(filtered[k]), std::isnan(series[k])) << "sample " << k;
  }
  EXPECT_EQ(filtered[91], series[91]);  // a run of one sample is left as it is
  const Eigen::VectorXd before = lowPassZeroPhase(series.head(40), 10.0, kRate_hz);
  const Eigen::VectorXd between = lowPassZeroPhase(series.segment(45, 45), 10.0, kRate_hz);
  EXPECT_LT((filtered.head(40) - before).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((filtered.segment(45, 45) - between).cwiseAbs().maxCoeff(), 1e-15);
  // And it did filter: the 30 Hz part is mostly gone from the middle of the first run.
  const Eigen::VectorXd slow = sine(120, 3.0);
  EXPECT_LT((filtered.segment(10, 20) - slow.segment(10, 20)).cwiseAbs().maxCoeff(), 0.03);
  EXPECT_GT((series.segment(10, 20) - slow.segment(10, 20)).cwiseAbs().maxCoeff(), 0.15);
}

TEST(LowPassZeroPhase, RefusesACutoffItCannotDesign) {
  const Eigen::VectorXd series = sine(20, 1.0);
  EXPECT_THROW(lowPassZeroPhase(series, 0.0, kRate_hz), std::invalid_argument);
  EXPECT_THROW(lowPassZeroPhase(series, -5.0, kRate_hz), std::invalid_argument);
  EXPECT_THROW(lowPassZeroPhase(series, 40.0, kRate_hz), std::invalid_argument);
  EXPECT_THROW(lowPassZeroPhase(series, kNaN, kRate_hz), std::invalid_argument);
  EXPECT_THROW(lowPassZeroPhase(series, 10.0, 0.0), std::invalid_argument);
  EXPECT_THROW(lowPassZeroPhase(series, 10.0, kNaN), std::invalid_argument);
  EXPECT_NO_THROW(lowPassZeroPhase(Eigen::VectorXd(), 10.0, kRate_hz));
}

}  // namespace
}  // namespace puttkin::validation
