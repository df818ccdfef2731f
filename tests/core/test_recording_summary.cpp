#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>

#include "core/io/recording_summary.h"

namespace puttkin::io {
namespace {

ImuRecording makeImu() {
  ImuRecording imu;
  imu.time_s = {0.0, 0.01, 0.02, 0.03};
  imu.acc_m_s2 = Eigen::MatrixX3d::Zero(4, 3);
  imu.acc_m_s2(2, 1) = std::numeric_limits<double>::quiet_NaN();
  imu.gyro_rad_s = Eigen::MatrixX3d::Constant(4, 3, std::numeric_limits<double>::quiet_NaN());
  imu.hasAcc = true;
  imu.rate_hz = 100.0;
  imu.rateSource = RateSource::SampleTimeFine;
  imu.gaps.push_back({2, 1, 7});
  imu.interpolated = {false, false, true, false};
  imu.provenance = {"a.txt", "xsens-mt-manager", {}};
  imu.provenance.warn("1 packet dropped before sample 2, filled by interpolation", 7);
  return imu;
}

TEST(RecordingSummary, ImuJsonCarriesTheContractKeys) {
  const RecordingSummary summary = summarize(makeImu());
  const auto json = nlohmann::json::parse(toJson(summary));
  EXPECT_EQ(json["schema"], "puttkin-inspect/1");
  EXPECT_EQ(json["file"], "a.txt");
  EXPECT_EQ(json["kind"], "imu");
  EXPECT_EQ(json["samples"], 4);
  EXPECT_DOUBLE_EQ(json["duration_s"].get<double>(), 0.03);
  EXPECT_EQ(json["rate_source"], "SampleTimeFine");
  EXPECT_EQ(json["channels"], nlohmann::json({"accelerometer"}));
  EXPECT_EQ(json["missing"], nlohmann::json({"gyroscope"}));
  EXPECT_EQ(json["nan_samples"], 1);
  EXPECT_EQ(json["dropped_packets"], 1);
  ASSERT_EQ(json["warnings"].size(), 1u);
  EXPECT_EQ(json["warnings"][0],
            "line 7: 1 packet dropped before sample 2, filled by interpolation");
}

TEST(RecordingSummary, MarkerSummaryCountsGaps) {
  MarkerRecording markers;
  markers.names = {"a", "b"};
  markers.rate_hz = 100.0;
  markers.positions_m = Eigen::MatrixXd::Zero(3, 6);
  markers.positions_m.block(1, 3, 1, 3).setConstant(std::numeric_limits<double>::quiet_NaN());
  markers.sourceUnits = "mm";
  markers.provenance = {"m.c3d", "c3d", {}};
  markers.provenance.warnAtOffset("POINT:FRAMES disagrees with the header", 600);
  const RecordingSummary summary = summarize(markers);
  EXPECT_EQ(summary.gapCount, 1u);
  EXPECT_EQ(summary.sampleCount, 3u);
  EXPECT_DOUBLE_EQ(summary.duration_s, 0.02);
  const auto json = nlohmann::json::parse(toJson(summary));
  EXPECT_EQ(json["frames"], 3);
  EXPECT_EQ(json["markers"], nlohmann::json({"a", "b"}));
  EXPECT_EQ(json["gaps"], 1);
  EXPECT_EQ(json["warnings"][0], "byte 600: POINT:FRAMES disagrees with the header");
  const std::string text = toText(summary);
  EXPECT_NE(text.find("gaps:      1 marker-frames"), std::string::npos) << text;
}

}  // namespace
}  // namespace puttkin::io

namespace puttkin::io {
namespace {

// Found by fuzz_detect_format: a marker name in Latin-1 made the JSON writer throw.
TEST(RecordingSummary, NamesThatAreNotUtf8StillGiveValidJson) {
  MarkerRecording markers;
  markers.names = {"Sujet:\xE9paule", "b\xFE"};
  markers.rate_hz = 100.0;
  markers.positions_m = Eigen::MatrixXd::Zero(1, 6);
  const auto json = nlohmann::json::parse(toJson(summarize(markers)));
  EXPECT_EQ(json["markers"].size(), 2u);
  EXPECT_EQ(json["markers"][0], "Sujet:\xEF\xBF\xBDpaule");  // U+FFFD replacement character
}

}  // namespace
}  // namespace puttkin::io
