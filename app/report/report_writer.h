#pragma once

#include "report/report_data.h"

namespace geocover::report {

/// Writes the report as an A4 PDF (QTextDocument printed through QPdfWriter: real text, so
/// pdftotext reads it back). Atomic: an old file stays intact if anything fails. Throws
/// InputError naming the file. Needs a QGuiApplication (fonts); any platform, offscreen too.
void writeReportPdf(const ReportData& report, const QString& path);

/// Writes the report as one stand-alone XHTML file, the pictures embedded as PNG data URIs.
void writeReportHtml(const ReportData& report, const QString& path);

} // namespace geocover::report
