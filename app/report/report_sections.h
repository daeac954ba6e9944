#pragma once

#include "report/report_html.h"

#include <QStringList>
#include <vector>

// The report's sections as XHTML fragments (report_html.cpp strings them together).
namespace geocover::report {

QString escaped(const QString& text);
QString projectName(const ReportSource& source);
/// <table> with a header row; cells are escaped; a cell starting with '=' is a number
/// (right-aligned), one starting with '#' a hash (monospace); the mark is dropped.
QString table(const QStringList& headers, const std::vector<QStringList>& rows,
              const QString& cssClass = {});
/// A two-column table of name and value.
QString facts(const std::vector<std::pair<QString, QString>>& rows);

QString summarySection(const ReportData& report);
QString panelSection(const ReportData& report);
QString settingsSection(const ReportData& report);
QString pluginSection(const ReportData& report);
QString viewsSection(const ReportData& report, const ImageSource& imageSource);
QString regionSection(const ReportData& report);
QString distributionSection(const ReportData& report, const ImageSource& imageSource);
QString viewpointSection(const ReportData& report);
QString travelSection(const ReportData& report);

} // namespace geocover::report
