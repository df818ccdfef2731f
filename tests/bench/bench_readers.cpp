// Reader throughput on generated files. Target (docs/FILE_FORMATS.md, "Speed"): 100,000 IMU
// rows in < 0.2 s.
// Run: build/release/tests/bench/puttkin_bench_readers --benchmark_repetitions=5

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "core/io/c3d_writer.h"
#include "core/io/imu_readers.h"
#include "core/io/marker_readers.h"
#include "core/io/marker_writers.h"

namespace {

constexpr int kImuRows = 100000;

// An Xsens MT Manager 2019 export as MT Manager writes it: tab separated, 6 decimals,
// PacketCounter, SampleTimeFine, accelerometer, gyroscope, magnetometer and quaternion.
std::string makeXsensExport(int rows) {
  std::string text =
      "// General information:\n//  MT Manager version: 2019.2.0\n"
      "// Device information:\n//  DeviceId: 00B40DE4\n// Coordinate system: ENU\n"
      "PacketCounter\tSampleTimeFine\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\t"
      "Mag_X\tMag_Y\tMag_Z\tQuat_q0\tQuat_q1\tQuat_q2\tQuat_q3\n";
  char line[512];
  for (int k = 0; k < rows; ++k) {
    const double t = k / 100.0;
    const double s = std::sin(t), c = std::cos(t);
    std::snprintf(line, sizeof line,
                  "%05d\t%u\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t"
                  "%.6f\t%.6f\t%.6f\t%.6f\n",
                  k % 65536, static_cast<unsigned>((1000000u + 100u * k) % 4294967296u), 0.1 * s,
                  0.2 * c, 9.81 + 0.01 * s, 0.5 * c, -0.3 * s, 0.1, 0.41, -0.12, 0.82, c, 0.0, 0.0,
                  s);
    text += line;
  }
  return text;
}

std::string makeNumericTable(int rows) {
  std::string text;
  char line[256];
  for (int k = 0; k < rows; ++k) {
    const double t = k / 100.0;
    std::snprintf(line, sizeof line, "%.4f %.6f %.6f %.6f %.6f %.6f %.6f\n", t, 0.1 * std::sin(t),
                  0.2, 9.81, 0.5 * std::cos(t), -0.3, 0.1);
    text += line;
  }
  return text;
}

puttkin::MarkerRecording makeMarkers(int frames, int markers) {
  puttkin::MarkerRecording recording;
  recording.rate_hz = 200.0;
  for (int m = 0; m < markers; ++m) recording.names.push_back("putter:m" + std::to_string(m));
  recording.positions_m.resize(frames, 3 * markers);
  for (int f = 0; f < frames; ++f) {
    for (int j = 0; j < 3 * markers; ++j) {
      recording.positions_m(f, j) = 0.5 + 0.1 * std::sin(0.01 * f + j);
    }
  }
  return recording;
}

void BM_ReadXsensMtManager100kRows(benchmark::State& state) {
  const std::string content = makeXsensExport(kImuRows);
  for (auto _ : state) {
    auto recording = puttkin::io::readXsensMtManager(content, "bench.txt");
    benchmark::DoNotOptimize(recording.acc_m_s2.data());
  }
  state.SetItemsProcessed(state.iterations() * kImuRows);
  state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(content.size()));
}
BENCHMARK(BM_ReadXsensMtManager100kRows)->Unit(benchmark::kMillisecond);

void BM_ReadNumericTable100kRows(benchmark::State& state) {
  const std::string content = makeNumericTable(kImuRows);
  for (auto _ : state) {
    auto recording = puttkin::io::readNumericImuTable(content, "bench.txt");
    benchmark::DoNotOptimize(recording.acc_m_s2.data());
  }
  state.SetItemsProcessed(state.iterations() * kImuRows);
}
BENCHMARK(BM_ReadNumericTable100kRows)->Unit(benchmark::kMillisecond);

// A long lab capture: 60 s at 200 Hz with 16 markers.
void BM_ReadViconCsv12kFrames16Markers(benchmark::State& state) {
  const std::string content = puttkin::io::writeViconCsv(makeMarkers(12000, 16));
  for (auto _ : state) {
    auto recording = puttkin::io::readViconCsv(content, "bench.csv");
    benchmark::DoNotOptimize(recording.positions_m.data());
  }
}
BENCHMARK(BM_ReadViconCsv12kFrames16Markers)->Unit(benchmark::kMillisecond);

void BM_ReadC3d12kFrames16Markers(benchmark::State& state) {
  const std::string content = puttkin::io::writeC3d(makeMarkers(12000, 16));
  for (auto _ : state) {
    auto recording = puttkin::io::readC3d(content, "bench.c3d");
    benchmark::DoNotOptimize(recording.positions_m.data());
  }
}
BENCHMARK(BM_ReadC3d12kFrames16Markers)->Unit(benchmark::kMillisecond);

}  // namespace
