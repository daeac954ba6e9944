#include "report/report_html.h"

#include "geometry/panel_mesh.h"
#include "report/report_sections.h"

namespace geocover::report {

QString percent(double fraction) {
    return QString::number(100.0 * fraction, 'f', 2) + " %";
}
QString millimetres(double value) {
    const QString text = QString::number(value, 'f', 1);
    return text == QLatin1String("-0.0") ? QStringLiteral("0.0") : text; // no signed zeros
}

QString reportXhtml(const ReportData& report, const ImageSource& imageSource, bool xmlDeclaration) {
    QString html;
    if (xmlDeclaration)
        html += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!DOCTYPE html>\n";
    html += "<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\">\n<head>\n"
            "<meta charset=\"UTF-8\"/>\n<title>" +
            escaped("GeoCover inspection plan report: " + projectName(report.source)) +
            "</title>\n<style type=\"text/css\">\n"
            "body { font-family: sans-serif; font-size: 9pt; }\n"
            "h1 { font-size: 16pt; } h2 { font-size: 12pt; margin-top: 12pt; }\n"
            "table { border-collapse: collapse; }\n"
            "td, th { border: 1px solid #999999; padding: 2px 4px; }\n"
            "th { background-color: #e8e8e8; text-align: left; }\n"
            "td.n { text-align: right; }\n"
            "td.code { font-family: monospace; white-space: nowrap; }\n"
            ".small { font-size: 7pt; }\n"
            "</style>\n</head>\n<body>\n";
    html += summarySection(report);
    html += panelSection(report);
    html += settingsSection(report);
    html += pluginSection(report);
    html += viewsSection(report, imageSource);
    html += regionSection(report);
    html += distributionSection(report, imageSource);
    html += viewpointSection(report);
    html += travelSection(report);
    html += "</body>\n</html>\n";
    return html;
}

} // namespace geocover::report
