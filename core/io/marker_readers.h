#pragma once
// Readers of optical marker recordings. Same error convention as the IMU readers: they
// throw ReadError (file, line or byte offset, reason) and return warnings in provenance.

#include <string>
#include <string_view>

#include "core/data/marker_recording.h"

namespace puttkin::io {

/// Vicon Nexus CSV: the "Trajectories" section wherever it starts in the file; rate from
/// the line after it; "Subject:Marker" names; units converted to metres; empty cells are
/// gaps; other sections ("Devices", ...) ignored; rows padded with commas accepted.
MarkerRecording readViconCsv(std::string_view content, const std::string& source);

/// C3D (c3d.org): Intel, DEC and MIPS processor types; int16 and float point data;
/// POINT:LABELS/RATE/UNITS/USED; negative residual = gap; analog data skipped.
MarkerRecording readC3d(std::string_view bytes, const std::string& source);

}  // namespace puttkin::io
