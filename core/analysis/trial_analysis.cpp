#include "core/analysis/trial_analysis.h"

#include <cmath>
#include <stdexcept>

namespace puttkin::analysis {
namespace {

void trim(ImuRecording& imu, std::size_t first, std::size_t count) {
  const auto begin = static_cast<Eigen::Index>(first);
  const auto rows = static_cast<Eigen::Index>(count);
  imu.acc_m_s2 = imu.acc_m_s2.middleRows(begin, rows).eval();
  imu.gyro_rad_s = imu.gyro_rad_s.middleRows(begin, rows).eval();
  auto cut = [&](auto& values) {
    if (values.empty()) return;
    values.assign(values.begin() + static_cast<std::ptrdiff_t>(first),
                  values.begin() + static_cast<std::ptrdiff_t>(first + count));
  };
  cut(imu.orientation);
  cut(imu.sampleTime_ticks);
  cut(imu.interpolated);
  cut(imu.time_s);
  const double start_s = imu.time_s.front();
  for (double& t : imu.time_s) t -= start_s;
}

}  // namespace

std::vector<std::string> alignOnSharedClock(std::vector<ImuRecording>& imus,
                                            const std::vector<std::string>& names) {
  std::vector<std::string> notes;
  if (imus.empty()) return notes;
  for (const ImuRecording& imu : imus) {
    if (imu.size() == 0) throw std::invalid_argument("an IMU recording is empty");
    if (std::abs(imu.rate_hz - imus[0].rate_hz) > 1e-6 * imus[0].rate_hz) {
      throw std::invalid_argument("the IMU recordings have different rates (" +
                                  std::to_string(imus[0].rate_hz) + " and " +
                                  std::to_string(imu.rate_hz) + " Hz)");
    }
  }
  bool allTicked = true;
  for (const ImuRecording& imu : imus) {
    allTicked = allTicked && imu.sampleTime_ticks.size() == imu.size() &&
                imu.sampleTimeTickRate_hz == imus[0].sampleTimeTickRate_hz;
  }
  if (!allTicked) {
    for (const ImuRecording& imu : imus) {
      if (imu.size() != imus[0].size()) {
        throw std::invalid_argument(
            "the IMU recordings have no shared sample clock (SampleTimeFine) and different "
            "sample counts: they cannot be aligned");
      }
    }
    return notes;
  }
  const double step = imus[0].sampleTimeTickRate_hz / imus[0].rate_hz;
  std::int64_t first = imus[0].sampleTime_ticks.front();
  std::int64_t last = imus[0].sampleTime_ticks.back();
  for (const ImuRecording& imu : imus) {
    first = std::max(first, imu.sampleTime_ticks.front());
    last = std::min(last, imu.sampleTime_ticks.back());
  }
  if (first > last) throw std::invalid_argument("the IMU recordings share no sample time");
  std::vector<std::size_t> begins;
  std::size_t count = 0;
  for (std::size_t i = 0; i < imus.size(); ++i) {
    const auto& ticks = imus[i].sampleTime_ticks;
    std::size_t begin = 0;
    while (begin < ticks.size() && ticks[begin] < first) ++begin;
    std::size_t end = begin;
    while (end < ticks.size() && ticks[end] <= last) ++end;
    if (std::abs(static_cast<double>(ticks[begin] - first)) > 0.5 * step) {
      throw std::invalid_argument("the '" + names.at(i) +
                                  "' recording's sample times are not on the others' grid");
    }
    if (i == 0) count = end - begin;
    if (end - begin != count) {
      throw std::invalid_argument(
          "the IMU recordings hold different numbers of samples over "
          "their shared time (" +
          std::to_string(count) + " and " + std::to_string(end - begin) +
          "): a dropped packet was not filled");
    }
    begins.push_back(begin);
  }
  for (std::size_t i = 0; i < imus.size(); ++i) {
    const std::size_t cutEnd = imus[i].size() - begins[i] - count;
    if (begins[i] > 0 || cutEnd > 0) {
      notes.push_back(names.at(i) + ": " + std::to_string(begins[i]) +
                      " samples cut at the start and " + std::to_string(cutEnd) +
                      " at the end to the time shared with the other IMUs");
      trim(imus[i], begins[i], count);
    }
  }
  return notes;
}

TrialAnalysis analyzeTrial(const std::string& trialName, const model::PutterModel& model,
                           std::vector<ImuRecording> imus, const MarkerRecording* markers,
                           const AnalysisSettings& settings,
                           const std::vector<std::string>& pipelines, const RunControl& control,
                           const estimation::PhaseOverride& phaseOverride) {
  estimation::checkSensorCount(model, imus.size());  // before the alignment reads names
  std::vector<std::string> names;
  for (const model::Sensor& sensor : model.sensors) names.push_back(sensor.name);
  TrialAnalysis analysis;
  analysis.trialName = trialName;
  analysis.notes = alignOnSharedClock(imus, names);
  analysis.input =
      estimation::makeEstimationInput(model, std::move(imus), settings.estimation.phases);
  analysis.input.phases =
      estimation::applyPhaseOverride(analysis.input.phases, phaseOverride, analysis.input.imus[0]);
  if (!phaseOverride.empty()) analysis.notes.push_back("phase boundaries set by hand");
  analysis.pipelines =
      estimation::runPipelines(pipelines, analysis.input, settings.estimation, control);
  if (markers == nullptr) return analysis;
  analysis.reference =
      validation::prepareReference(model, *markers, analysis.input.imus, settings.validation);
  if (!analysis.reference->sync.ok()) {
    analysis.notes.push_back("time sync with the markers failed: " +
                             analysis.reference->sync.message);
  }
  for (const estimation::PipelineResult& result : analysis.pipelines) {
    std::vector<Trajectory> estimates;
    for (const estimation::SensorEstimate& sensor : result.sensors) {
      estimates.push_back(sensor.trajectory);
    }
    analysis.validations.push_back(
        validation::validateEstimates(*analysis.reference, estimates, analysis.input.phases));
    if (!analysis.validations.back().alignment.ok()) {
      analysis.notes.push_back(result.pipeline + ": lab alignment failed (" +
                               validation::toString(analysis.validations.back().alignment.status) +
                               ")");
    }
  }
  return analysis;
}

}  // namespace puttkin::analysis
