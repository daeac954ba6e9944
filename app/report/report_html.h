#pragma once

#include "report/report_data.h"

#include <functional>

namespace geocover::report {

/// Where an image of the report comes from: a resource name for the PDF's QTextDocument, a
/// data: URI for the stand-alone HTML file.
using ImageSource = std::function<QString(const ReportImage&)>;

/// The report as XHTML (well-formed XML; QTextDocument lays out the same markup for the PDF).
/// Every number is formatted without the locale, so the same project gives the same text;
/// the date and host appear only in context.generated. `xmlDeclaration` is for the file.
QString reportXhtml(const ReportData& report, const ImageSource& imageSource, bool xmlDeclaration);

/// How the report prints a fraction as a percentage ("97.35 %"), and an area or a coordinate
/// ("1234.5"): the tests format the CLI's JSON the same way to find it in the PDF's text.
QString percent(double fraction);
QString millimetres(double value);

} // namespace geocover::report
