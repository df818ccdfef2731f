#pragma once
// What the workstation's plots (ui/plots) and the report's figures (ui/report) draw alike:
// the tick steps of a value axis and the colours of the pipelines and the reference. Needs
// QtGui only (the report library links it without Widgets). Pure functions; any thread.

#include <QColor>
#include <QString>

namespace puttkin::ui {

/// A round tick step (1, 2 or 5 times a power of ten, the nearest to span / intervals) that
/// cuts `span` into about `intervals` (>= 1) pieces, and at least two, so that a range always
/// shows two labels or more. 1 when `span` is not positive and finite.
double roundTickStep(double span, int intervals);

/// The decimals a tick label at multiples of `step` (> 0) needs and no more: "100", "1.5",
/// "0.02".
int tickDecimals(double step);

/// The colour of pipeline `pipeline` in every plot and figure: standard grey-blue, partial
/// orange, proposed green, fused purple; any other from a palette by its `position` among
/// the pipelines shown.
QColor pipelineColour(const QString& pipeline, int position);

/// The colour of the marker reference in every plot and figure (drawn dashed).
QColor referenceColour();

}  // namespace puttkin::ui
