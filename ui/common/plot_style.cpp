#include "ui/common/plot_style.h"

#include <algorithm>
#include <cmath>

namespace puttkin::ui {

double roundTickStep(double span, int intervals) {
  if (!(span > 0.0) || !std::isfinite(span)) return 1.0;
  const double raw = span / std::max(1, intervals);
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  const double mantissa = raw / power;
  const double round = mantissa < 1.5 ? 1.0 : mantissa < 3.5 ? 2.0 : mantissa < 7.5 ? 5.0 : 10.0;
  double step = round * power;
  // Fewer than two intervals may leave a single label, or none, inside the range.
  while (span / step < 2.0) {
    const double leading = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    step *= leading < 3.5 ? 0.5 : 0.4;  // 1 -> 0.5, 2 -> 1, 5 -> 2
  }
  return step;
}

int tickDecimals(double step) {
  return std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
}

QColor pipelineColour(const QString& pipeline, int position) {
  if (pipeline == QLatin1String("standard")) return QColor(0x5B, 0x7A, 0x99);
  if (pipeline == QLatin1String("partial")) return QColor(0xE6, 0x7E, 0x22);
  if (pipeline == QLatin1String("proposed")) return QColor(0x2E, 0x9E, 0x4F);
  if (pipeline == QLatin1String("fused")) return QColor(0x7E, 0x57, 0xC2);
  // Apart from the four above and from black (the reference) and the cursor's magenta.
  static const QColor kPalette[] = {QColor(0x00, 0x97, 0xA7), QColor(0x8D, 0x6E, 0x63),
                                    QColor(0xC6, 0x28, 0x28), QColor(0x9E, 0x9D, 0x24)};
  constexpr int kPaletteSize = static_cast<int>(sizeof(kPalette) / sizeof(kPalette[0]));
  return kPalette[((position % kPaletteSize) + kPaletteSize) % kPaletteSize];
}

QColor referenceColour() {
  return QColor(Qt::black);
}

}  // namespace puttkin::ui
