#pragma once
// Per-sample quantities of one trajectory that the workstation plots next to the pipelines'
// bounds: the speed |v| (the static-phase stationarity bound) and the height above address
// (the swing's head-height band). Both are defined as the proposed pipeline's constraints
// define them (core/estimation/stroke_problem.cpp), so that a plotted curve and its band are
// the same numbers the optimiser saw. The frame must have z up (the navigation frame of an
// estimate and the lab frame of the markers both do).
//
// Threads: pure functions; call them from any thread.

#include <vector>

#include "core/data/trajectory.h"
#include "core/estimation/phase_segmentation.h"

namespace puttkin::analysis {

/// |v| of every sample, m/s; NaN where the sample is not valid or its velocity not finite.
/// Throws std::invalid_argument when the velocity has not one row per sample or `valid` is
/// neither empty nor one flag per sample.
std::vector<double> speed_m_s(const Trajectory& trajectory);

/// The height at address, m: the mean position z over the samples of `address` (the first
/// static window) that are valid with a finite z; NaN when there is none. Throws
/// std::invalid_argument when `address` is not within the trajectory (begin > end or end past
/// the last sample), or the position has not one row per sample or `valid` is neither empty
/// nor one flag per sample.
double addressHeight_m(const Trajectory& trajectory, const estimation::SampleRange& address);

/// z - addressHeight_m(trajectory, address) of every sample, m; NaN where the sample is not
/// valid or its z not finite, and everywhere when the address height is NaN. Throws as
/// addressHeight_m().
std::vector<double> heightAboveAddress_m(const Trajectory& trajectory,
                                         const estimation::SampleRange& address);

}  // namespace puttkin::analysis
