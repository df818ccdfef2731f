// Cross-checks between real marker files that hold the same trial in two formats.

#include <gtest/gtest.h>

#include <cmath>

#include "core/io/file_format.h"
#include "tests/test_support.h"

namespace puttkin::io {
namespace {

// pyomeca's Vicon Nexus trial: the C3D and the Nexus CSV export of the same 580 frames.
TEST(RealMarkerFiles, PyomecaC3dAndNexusCsvAgree) {
  const auto c3dPath = test::externalData("pyomeca-vicon-nexus/markers_analogs.c3d");
  const auto csvPath = test::externalData("pyomeca-vicon-nexus/markers.csv");
  PUTTKIN_REQUIRE_EXTERNAL(c3dPath);
  PUTTKIN_REQUIRE_EXTERNAL(csvPath);
  const MarkerRecording c3d = readMarkerFile(c3dPath.string());
  const MarkerRecording csv = readMarkerFile(csvPath.string());
  ASSERT_EQ(c3d.names, csv.names);
  ASSERT_EQ(c3d.frameCount(), csv.frameCount());
  EXPECT_EQ(c3d.rate_hz, csv.rate_hz);
  EXPECT_EQ(c3d.firstFrame, csv.firstFrame);
  std::size_t gapsInBoth = 0;
  double maxDifference_m = 0.0;
  for (std::size_t frame = 0; frame < c3d.frameCount(); ++frame) {
    for (std::size_t marker = 0; marker < c3d.markerCount(); ++marker) {
      ASSERT_EQ(c3d.isGap(frame, marker), csv.isGap(frame, marker))
          << c3d.names[marker] << " frame " << frame;
      if (c3d.isGap(frame, marker)) {
        ++gapsInBoth;
        continue;
      }
      maxDifference_m = std::max(
          maxDifference_m,
          (c3d.position(frame, marker) - csv.position(frame, marker)).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_EQ(gapsInBoth, 305u);
  EXPECT_LE(maxDifference_m, 0.005e-3);  // the CSV's 6 significant digits
}

}  // namespace
}  // namespace puttkin::io
