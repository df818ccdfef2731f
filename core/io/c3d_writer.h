#pragma once
// C3D writer: marker trajectories to a C3D file that readC3d and other C3D tools read.

#include <string>

#include "core/data/marker_recording.h"

namespace puttkin::io {

/// The bytes of a C3D file holding `markers`: Intel processor type, float point data
/// (POINT:SCALE < 0), positions in mm, one header block, the parameter section from block 2
/// (groups POINT and ANALOG; POINT:USED, SCALE, RATE, FRAMES, DATA_START, UNITS = "mm",
/// LABELS, continued in LABELS2... beyond 255 markers) and the data zero-padded to whole
/// blocks. A gap (any coordinate not finite) is written as residual -1 with coordinates 0;
/// a valid sample has residual 0. No analog data.
/// Throws std::runtime_error when C3D cannot hold the recording: no markers or more than
/// 32767, rate not a positive float, a name longer than 255 bytes, frame numbers outside
/// 0..65535 (firstFrame < 0 or firstFrame + frames - 1 > 65535), or positions_m not
/// frames x (3 x names).
std::string writeC3d(const MarkerRecording& markers);

}  // namespace puttkin::io
