#pragma once
// The session report (core/session/session_report.h) painted as a PDF: A4 portrait, vector
// text and figures (QPdfWriter; fonts embedded, so pdftotext reads the tables back), a title
// block on the first page, every section on a new page, page numbers "Page i of N" in the
// footer. Tables that run past a page continue on the next with their header repeated.
//
// Threads: any thread (QPdfWriter and QPainter on it need no GUI thread; a QGuiApplication
// must exist for the fonts, e.g. under the offscreen platform).

#include <QString>

#include "core/common/run_control.h"
#include "core/session/session_report.h"

namespace puttkin::ui {

/// Writes `document` to `path` atomically (a cancelled or failed write leaves no file and an
/// existing one unchanged). Progress: one RunProgress per section painted (stage "report",
/// evaluation = sections done, fraction = sections done / all). Returns the page count; 0
/// when cancelled. Throws io::WriteError naming the file when it cannot be written.
int writePdfReport(const analysis::ReportDocument& document, const QString& path,
                   const RunControl& control = {});

}  // namespace puttkin::ui
