#pragma once
// Optical marker trajectories (stereophotogrammetry) in metres, gaps as NaN.

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

#include "core/data/provenance.h"

namespace puttkin {

/// Marker positions per frame. `positions_m` has one row per frame and three columns per
/// marker (x, y, z of marker j in columns 3j..3j+2); an occluded sample is NaN in all
/// three. Positions are in metres whatever the file used (`sourceUnits` says what it was).
struct MarkerRecording {
  std::vector<std::string> names;  ///< as in the file, e.g. "boite:gauche_ext"
  double rate_hz = 0.0;
  int firstFrame = 1;             ///< frame number of row 0 in the file's numbering
  Eigen::MatrixXd positions_m;    ///< frames x (3 * markers)
  std::string sourceUnits = "m";  ///< units the file stated ("mm", "m", ...)
  Provenance provenance;

  std::size_t frameCount() const { return static_cast<std::size_t>(positions_m.rows()); }
  std::size_t markerCount() const { return names.size(); }
  double time_s(std::size_t frame) const { return static_cast<double>(frame) / rate_hz; }
  double duration_s() const {
    return frameCount() < 2 ? 0.0 : static_cast<double>(frameCount() - 1) / rate_hz;
  }

  /// Position of marker `marker` at `frame` (NaN when occluded).
  Eigen::Vector3d position(std::size_t frame, std::size_t marker) const {
    return positions_m
        .block<1, 3>(static_cast<Eigen::Index>(frame), static_cast<Eigen::Index>(3 * marker))
        .transpose();
  }
  bool isGap(std::size_t frame, std::size_t marker) const;
  /// Number of (frame, marker) samples that are gaps.
  std::size_t gapCount() const;
  /// Index of the marker with this exact name, if any.
  std::optional<std::size_t> indexOf(const std::string& name) const;
};

}  // namespace puttkin
