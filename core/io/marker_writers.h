#pragma once
// Writers of optical marker recordings. They return the file's text (write it with
// writeFileAtomically) and throw WriteError when the recording cannot be represented.

#include <string>

#include "core/data/marker_recording.h"

namespace puttkin::io {

/// The recording as a Vicon Nexus CSV "Trajectories" section, as Nexus writes it:
/// "Trajectories", the rate, the names row (each name in the first of its three columns,
/// after two empty ones), "Frame,Sub Frame,X,Y,Z,...", the units row ",,mm,mm,mm,...",
/// then one row per frame numbered from `firstFrame` (Sub Frame 0), coordinates in mm
/// with '.' as decimal separator whatever the locale and `significantDigits` significant
/// digits (default 15: exact to
/// far better than 1e-6 mm), a gap as three empty fields (a sample with any NaN
/// coordinate is written as a gap). LF line endings.
/// Throws WriteError (no path) when the rate is not a positive number, positions_m has not
/// 3 columns per name, a coordinate is infinite, or a name could not be read back as it is:
/// empty, holding a comma, CR or LF, or with surrounding spaces, tabs or double quotes.
std::string writeViconCsv(const MarkerRecording& markers, int significantDigits = 15);

}  // namespace puttkin::io
