#include "ui/report/pdf_report.h"

#include <QFont>
#include <QFontMetricsF>
#include <QImage>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPainterPath>
#include <QPdfWriter>
#include <QSaveFile>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>

#include "core/io/atomic_file.h"
#include "ui/common/plot_style.h"

namespace puttkin::ui {
namespace {

// Layout in points (1/72 inch): the writer's resolution is set to 72 dpi.
constexpr double kPageWidth = 595.0;  // A4
constexpr double kPageHeight = 842.0;
constexpr double kMargin = 42.0;
constexpr double kContentWidth = kPageWidth - 2.0 * kMargin;
constexpr double kHeaderBottom = kMargin + 14.0;      // below the running header's rule
constexpr double kFooterTop = kPageHeight - kMargin;  // the footer's baseline area starts here
constexpr double kFigureHeight = 180.0;
constexpr double kFigureGap = 14.0;
constexpr double kBodyPoints = 9.0;
constexpr double kTablePoints = 7.5;
constexpr double kSmallestTablePoints = 5.0;
// Tick intervals asked of roundTickStep() on a figure's plot (about 210 x 120 pt); it gives 2
// to 5 up the side and 3 to 7 along the bottom, room enough for 5.5 pt labels.
constexpr int kValueTickIntervals = 3;
constexpr int kHorizontalTickIntervals = 4;
const QColor kInk(0x20, 0x20, 0x20);
const QColor kGrey(0x70, 0x70, 0x70);
const QColor kRule(0xB0, 0xB0, 0xB0);
const QColor kStripe(0xF2, 0xF2, 0xF2);
const QColor kGrid(0xE4, 0xE4, 0xE4);

QFont font(double points, bool bold = false) {
  QFont f(QStringLiteral("DejaVu Sans"));
  f.setPointSizeF(points);
  f.setBold(bold);
  return f;
}

QString text(const std::string& value) {
  return QString::fromStdString(value);
}

/// Text is measured on a 72-dpi device, the writer's resolution, so that one point is one
/// unit both when the pages are laid out and when they are painted.
const QPaintDevice* layoutDevice() {
  static const QImage device = [] {
    QImage image(1, 1, QImage::Format_RGB32);
    image.setDotsPerMeterX(2835);  // 72 dpi
    image.setDotsPerMeterY(2835);
    return image;
  }();
  return &device;
}

QFontMetricsF metrics(const QFont& f) {
  return QFontMetricsF(f, layoutDevice());
}

QColor sourceColour(const std::string& source, int position) {
  if (source == analysis::kReferenceSource) return referenceColour();
  return pipelineColour(text(source), position);
}

QString tickLabel(double value, double step) {
  return QString::number(std::abs(value) < 1e-9 * step ? 0.0 : value, 'f', tickDecimals(step));
}

struct Range {
  double low = std::numeric_limits<double>::infinity();
  double high = -std::numeric_limits<double>::infinity();
  void add(double value) {
    if (!std::isfinite(value)) return;
    low = std::min(low, value);
    high = std::max(high, value);
  }
  bool empty() const { return !(low <= high); }
  /// Widens a single value or nothing to a usable span, then pads by `fraction` each side.
  void settle(double fraction) {
    if (empty()) {
      low = 0.0;
      high = 1.0;
    }
    if (high - low < 1e-9 * std::max(1.0, std::abs(high))) {
      low -= 0.5;
      high += 0.5;
    }
    const double pad = fraction * (high - low);
    low -= pad;
    high += pad;
  }
};

/// Paints one page after another; with `painter` null it only counts (the first pass, which
/// gives the page total the footers print).
class PageWriter {
 public:
  PageWriter(QPainter* painter, QPdfWriter* writer, const analysis::ReportDocument& document,
             int totalPages)
      : painter_(painter), writer_(writer), document_(document), totalPages_(totalPages) {}

  int pages() const { return page_; }

  void startSection() {
    if (page_ > 0 && writer_) writer_->newPage();
    ++page_;
    y_ = kHeaderBottom + 8.0;
    paintFrame();
  }

  /// The vertical room left on the page.
  double room() const { return kFooterTop - 14.0 - y_; }
  void ensureRoom(double height) {
    if (height <= room()) return;
    if (writer_) writer_->newPage();
    ++page_;
    y_ = kHeaderBottom + 8.0;
    paintFrame();
  }

  void titleBlock() {
    const QFont title = font(20.0, true);
    ensureRoom(60.0);
    if (painter_) {
      painter_->setFont(title);
      painter_->setPen(kInk);
      painter_->drawText(QPointF(kMargin, y_ + 20.0), text(document_.title));
    }
    y_ += 34.0;
    const QFont label = font(kBodyPoints, true);
    const QFont value = font(kBodyPoints);
    for (const auto& [name, content] : document_.titleBlock) {
      if (painter_) {
        painter_->setFont(label);
        painter_->drawText(QPointF(kMargin, y_ + 10.0), text(name));
        painter_->setFont(value);
        painter_->drawText(
            QRectF(kMargin + 90.0, y_, kContentWidth - 90.0, 14.0),
            Qt::AlignLeft | Qt::AlignVCenter | Qt::TextSingleLine,
            metrics(value).elidedText(text(content), Qt::ElideMiddle, kContentWidth - 90.0));
      }
      y_ += 14.0;
    }
    y_ += 6.0;
    rule();
  }

  void heading(const std::string& heading) {
    ensureRoom(30.0);
    if (painter_) {
      painter_->setFont(font(13.0, true));
      painter_->setPen(kInk);
      painter_->drawText(QPointF(kMargin, y_ + 14.0), text(heading));
    }
    y_ += 22.0;
  }

  /// Text wrapped to the content width.
  void paragraph(const std::string& line, double points = kBodyPoints, QColor colour = kInk) {
    const QFont f = font(points);
    const QRectF bounds =
        metrics(f).boundingRect(QRectF(0, 0, kContentWidth, 1e6), Qt::TextWordWrap, text(line));
    ensureRoom(bounds.height() + 3.0);
    if (painter_) {
      painter_->setFont(f);
      painter_->setPen(colour);
      painter_->drawText(QRectF(kMargin, y_, kContentWidth, bounds.height() + 1.0),
                         Qt::TextWordWrap, text(line));
    }
    y_ += bounds.height() + 3.0;
  }

  void figures(const std::vector<analysis::ReportFigure>& figures) {
    const double width = (kContentWidth - kFigureGap) / 2.0;
    for (std::size_t i = 0; i < figures.size(); i += 2) {
      ensureRoom(kFigureHeight + kFigureGap);
      for (std::size_t j = i; j < std::min(i + 2, figures.size()); ++j) {
        const double x = kMargin + static_cast<double>(j - i) * (width + kFigureGap);
        if (painter_) paintFigure(figures[j], QRectF(x, y_, width, kFigureHeight));
      }
      y_ += kFigureHeight + kFigureGap;
    }
  }

  void table(const analysis::ReportTable& table) {
    // The largest font (up to kTablePoints) at which the columns fit the content width.
    double points = kTablePoints;
    std::vector<double> widths;
    for (;; points -= 0.5) {
      widths = columnWidths(table, points);
      double total = 0.0;
      for (const double w : widths) total += w;
      if (total <= kContentWidth || points <= kSmallestTablePoints) {
        // Spread the spare width over the columns but the first.
        if (total < kContentWidth && widths.size() > 1) {
          const double extra = (kContentWidth - total) / static_cast<double>(widths.size() - 1);
          for (std::size_t c = 1; c < widths.size(); ++c) widths[c] += extra;
        }
        break;
      }
    }
    const double rowHeight = points * 1.75;
    const QFont body = font(points);
    const QFont bold = font(points, true);
    const auto headerRow = [&] {
      if (painter_) paintRow(table.header, widths, bold, rowHeight, false, true);
      y_ += rowHeight;
    };
    ensureRoom(16.0 + 2.0 * rowHeight);
    if (painter_) {
      painter_->setFont(font(kBodyPoints, true));
      painter_->setPen(kInk);
      painter_->drawText(QPointF(kMargin, y_ + 10.0), text(table.title));
    }
    y_ += 15.0;
    headerRow();
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
      if (rowHeight > room()) {
        ensureRoom(rowHeight * 2.0);
        headerRow();
      }
      if (painter_) paintRow(table.rows[r], widths, body, rowHeight, r % 2 == 1, false);
      y_ += rowHeight;
    }
    y_ += 3.0;
    if (!table.note.empty()) paragraph(table.note, 6.5, kGrey);
    y_ += 8.0;
  }

 private:
  void rule() {
    if (painter_) {
      painter_->setPen(QPen(kRule, 0.5));
      painter_->drawLine(QPointF(kMargin, y_), QPointF(kPageWidth - kMargin, y_));
    }
    y_ += 8.0;
  }

  /// The running header and the footer with the page number.
  void paintFrame() {
    if (!painter_) return;
    painter_->setFont(font(7.0));
    painter_->setPen(kGrey);
    std::string session;
    std::string date;
    std::string program;
    for (const auto& [name, value] : document_.titleBlock) {
      if (name == "Session") session = value;
      if (name == "Date") date = value;
      if (name == "Program") program = value;
    }
    painter_->drawText(QPointF(kMargin, kMargin + 6.0),
                       text(document_.title + " \u00b7 " + session));
    painter_->setPen(QPen(kRule, 0.5));
    painter_->drawLine(QPointF(kMargin, kHeaderBottom - 4.0),
                       QPointF(kPageWidth - kMargin, kHeaderBottom - 4.0));
    painter_->setPen(kGrey);
    const QRectF footer(kMargin, kFooterTop, kContentWidth, 12.0);
    painter_->drawText(footer, Qt::AlignLeft | Qt::AlignVCenter, text(program + " \u00b7 " + date));
    painter_->drawText(footer, Qt::AlignRight | Qt::AlignVCenter,
                       QStringLiteral("Page %1 of %2").arg(page_).arg(totalPages_));
  }

  static std::vector<double> columnWidths(const analysis::ReportTable& table, double points) {
    const QFontMetricsF body = metrics(font(points));
    const QFontMetricsF bold = metrics(font(points, true));
    std::vector<double> widths(table.header.size(), 0.0);
    for (std::size_t c = 0; c < table.header.size(); ++c) {
      widths[c] = bold.horizontalAdvance(text(table.header[c]));
      for (const auto& row : table.rows) {
        if (c < row.size()) widths[c] = std::max(widths[c], body.horizontalAdvance(text(row[c])));
      }
      widths[c] += 2.0 * points;  // padding
    }
    return widths;
  }

  void paintRow(const std::vector<std::string>& cells, const std::vector<double>& widths,
                const QFont& f, double height, bool striped, bool header) {
    if (striped) painter_->fillRect(QRectF(kMargin, y_, kContentWidth, height), kStripe);
    painter_->setFont(f);
    painter_->setPen(kInk);
    double x = kMargin;
    const double pad = 0.5 * f.pointSizeF();
    for (std::size_t c = 0; c < widths.size() && c < cells.size(); ++c) {
      const QRectF cell(x + pad, y_, widths[c] - 2.0 * pad, height);
      painter_->drawText(cell, (c == 0 ? Qt::AlignLeft : Qt::AlignRight) | Qt::AlignVCenter,
                         text(cells[c]));
      x += widths[c];
    }
    if (header) {
      painter_->setPen(QPen(kInk, 0.6));
      painter_->drawLine(QPointF(kMargin, y_ + height),
                         QPointF(kMargin + kContentWidth, y_ + height));
    }
  }

  void paintFigure(const analysis::ReportFigure& figure, const QRectF& box) {
    QPainter& p = *painter_;
    p.save();
    p.setFont(font(8.0, true));
    p.setPen(kInk);
    p.drawText(QRectF(box.left(), box.top(), box.width(), 12.0), Qt::AlignLeft | Qt::AlignVCenter,
               text(figure.title));
    // The legend: one swatch per series, on one or two lines under the title.
    p.setFont(font(6.0));
    const QFontMetricsF legendMetrics = metrics(p.font());
    double legendX = box.left();
    double legendY = box.top() + 14.0;
    for (std::size_t s = 0; s < figure.series.size(); ++s) {
      const QString name = text(figure.series[s].name);
      const double width = 12.0 + legendMetrics.horizontalAdvance(name) + 8.0;
      if (legendX + width > box.right()) {
        legendX = box.left();
        legendY += 9.0;
      }
      p.fillRect(QRectF(legendX, legendY + 2.0, 8.0, 4.0),
                 sourceColour(figure.series[s].source, static_cast<int>(s)));
      p.setPen(kInk);
      p.drawText(QPointF(legendX + 11.0, legendY + 6.5), name);
      legendX += width;
    }
    const bool bars = !figure.categories.empty();
    const QRectF plot(box.left() + 34.0, legendY + 14.0, box.width() - 40.0,
                      box.bottom() - (legendY + 14.0) - (bars ? 30.0 : 22.0));

    Range xs;
    Range ys;
    const bool anySetsRange =
        std::any_of(figure.series.begin(), figure.series.end(),
                    [](const analysis::ReportSeries& series) { return series.setsRange; });
    for (const analysis::ReportSeries& series : figure.series) {
      if (anySetsRange && !series.setsRange) continue;
      for (const Eigen::Vector2d& point : series.points) {
        if (!point.allFinite()) continue;
        xs.add(point.x());
        ys.add(point.y());
      }
    }
    if (bars) {
      xs.low = -0.5;
      xs.high = static_cast<double>(figure.categories.size()) - 0.5;
      ys.add(0.0);
      if (ys.empty()) ys = Range{0.0, 1.0};
      ys.high += 0.05 * (ys.high - ys.low);
    } else {
      xs.settle(0.02);
      ys.settle(0.06);
    }
    if (figure.equalScale && !xs.empty() && !ys.empty()) {
      // One mm as long on both axes: widen the range that has room to spare.
      const double perX = (xs.high - xs.low) / plot.width();
      const double perY = (ys.high - ys.low) / plot.height();
      if (perX > perY) {
        const double extra = 0.5 * (perX * plot.height() - (ys.high - ys.low));
        ys.low -= extra;
        ys.high += extra;
      } else {
        const double extra = 0.5 * (perY * plot.width() - (xs.high - xs.low));
        xs.low -= extra;
        xs.high += extra;
      }
    }
    const auto toPage = [&](double x, double y) {
      return QPointF(plot.left() + (x - xs.low) / (xs.high - xs.low) * plot.width(),
                     plot.bottom() - (y - ys.low) / (ys.high - ys.low) * plot.height());
    };

    // Grid and ticks.
    p.setFont(font(5.5));
    const double yStep = roundTickStep(ys.high - ys.low, kValueTickIntervals);
    for (double y = std::ceil(ys.low / yStep) * yStep; y <= ys.high + 1e-9 * yStep; y += yStep) {
      const QPointF at = toPage(xs.low, y);
      p.setPen(QPen(kGrid, 0.4));
      p.drawLine(at, QPointF(plot.right(), at.y()));
      p.setPen(kGrey);
      p.drawText(QRectF(box.left(), at.y() - 5.0, 31.0, 10.0), Qt::AlignRight | Qt::AlignVCenter,
                 tickLabel(y, yStep));
    }
    if (!bars) {
      const double xStep = roundTickStep(xs.high - xs.low, kHorizontalTickIntervals);
      for (double x = std::ceil(xs.low / xStep) * xStep; x <= xs.high + 1e-9 * xStep; x += xStep) {
        const QPointF at = toPage(x, ys.low);
        p.setPen(QPen(kGrid, 0.4));
        p.drawLine(QPointF(at.x(), plot.top()), at);
        p.setPen(kGrey);
        p.drawText(QRectF(at.x() - 20.0, plot.bottom() + 1.0, 40.0, 8.0), Qt::AlignCenter,
                   tickLabel(x, xStep));
      }
    }
    p.setPen(QPen(kInk, 0.6));
    p.drawRect(plot);
    p.setFont(font(6.5));
    p.drawText(QRectF(plot.left(), box.bottom() - 10.0, plot.width(), 10.0), Qt::AlignCenter,
               text(figure.xLabel));
    p.save();
    p.translate(box.left() + 4.0, plot.center().y());
    p.rotate(-90.0);
    p.drawText(QRectF(-plot.height() / 2.0, -6.0, plot.height(), 10.0), Qt::AlignCenter,
               text(figure.yLabel));
    p.restore();

    p.setClipRect(plot);
    if (bars) {
      const double sets = static_cast<double>(std::max<std::size_t>(1, figure.series.size()));
      const double barWidth = 0.8 / sets;
      for (std::size_t s = 0; s < figure.series.size(); ++s) {
        const QColor colour = sourceColour(figure.series[s].source, static_cast<int>(s));
        const auto& points = figure.series[s].points;
        for (std::size_t k = 0; k < points.size(); ++k) {
          if (!std::isfinite(points[k].y())) continue;
          const double left = static_cast<double>(k) - 0.4 + barWidth * static_cast<double>(s);
          p.fillRect(QRectF(toPage(left, points[k].y()), toPage(left + barWidth, 0.0)), colour);
        }
      }
    } else {
      for (std::size_t s = 0; s < figure.series.size(); ++s) {
        const analysis::ReportSeries& series = figure.series[s];
        const QColor colour = sourceColour(series.source, static_cast<int>(s));
        if (series.dots) {
          p.setPen(Qt::NoPen);
          p.setBrush(colour);
          for (const Eigen::Vector2d& point : series.points) {
            if (point.allFinite()) p.drawEllipse(toPage(point.x(), point.y()), 1.7, 1.7);
          }
          continue;
        }
        QPainterPath path;
        bool drawing = false;
        for (const Eigen::Vector2d& point : series.points) {
          if (!point.allFinite()) {
            drawing = false;
            continue;
          }
          const QPointF at = toPage(point.x(), point.y());
          if (drawing) {
            path.lineTo(at);
          } else {
            path.moveTo(at);
            drawing = true;
          }
        }
        QPen pen(colour, series.source == analysis::kReferenceSource ? 0.6 : 0.9);
        if (series.source == analysis::kReferenceSource) pen.setStyle(Qt::DashLine);
        p.setPen(pen);
        p.setBrush(Qt::NoBrush);
        p.drawPath(path);
      }
    }
    p.setClipping(false);
    if (bars) {
      // Category labels under the bars, turned to read upwards.
      p.setFont(font(4.5));
      p.setPen(kGrey);
      for (std::size_t k = 0; k < figure.categories.size(); ++k) {
        const QPointF at = toPage(static_cast<double>(k), ys.low);
        p.save();
        p.translate(at.x() + 1.5, at.y() + 2.0);
        p.rotate(-90.0);
        p.drawText(QRectF(-26.0, -4.0, 26.0, 8.0), Qt::AlignRight | Qt::AlignVCenter,
                   text(figure.categories[k]));
        p.restore();
      }
    }
    p.restore();
  }

  QPainter* painter_;
  QPdfWriter* writer_;
  const analysis::ReportDocument& document_;
  int totalPages_;
  int page_ = 0;
  double y_ = 0.0;
};

/// Lays out (painter null) or paints every section; false when cancelled.
bool layOut(PageWriter& pages, const analysis::ReportDocument& document,
            const RunControl& control) {
  for (std::size_t s = 0; s < document.sections.size(); ++s) {
    if (control.cancelRequested()) return false;
    const analysis::ReportSection& section = document.sections[s];
    pages.startSection();
    if (s == 0) pages.titleBlock();
    pages.heading(section.heading);
    for (const std::string& line : section.lines) pages.paragraph(line);
    pages.figures(section.figures);
    for (const analysis::ReportTable& table : section.tables) pages.table(table);
    RunProgress progress;
    progress.stage = "report";
    progress.fraction = static_cast<double>(s + 1) / static_cast<double>(document.sections.size());
    progress.evaluation = static_cast<int>(s + 1);
    control.report(progress);
  }
  return true;
}

}  // namespace

int writePdfReport(const analysis::ReportDocument& document, const QString& path,
                   const RunControl& control) {
  PageWriter counter(nullptr, nullptr, document, 0);
  if (!layOut(counter, document, RunControl{{}, control.cancel})) return 0;

  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) {
    throw io::WriteError(path.toStdString(), file.errorString().toStdString());
  }
  bool finished = false;
  {
    QPdfWriter writer(&file);
    writer.setResolution(72);
    writer.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait, QMarginsF()));
    writer.setTitle(QString::fromStdString(document.title));
    writer.setCreator(QStringLiteral("Puttkin"));
    QPainter painter(&writer);
    painter.setRenderHint(QPainter::Antialiasing);
    PageWriter pages(&painter, &writer, document, counter.pages());
    finished = layOut(pages, document, control);
    painter.end();
  }
  if (!finished) {
    file.cancelWriting();
    return 0;
  }
  if (!file.commit()) {
    throw io::WriteError(path.toStdString(), file.errorString().toStdString());
  }
  return counter.pages();
}

}  // namespace puttkin::ui
