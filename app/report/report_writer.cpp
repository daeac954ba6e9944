#include "report/report_writer.h"

#include "geometry/error.h"
#include "report/report_html.h"

#include <QBuffer>
#include <QPageSize>
#include <QPdfWriter>
#include <QSaveFile>
#include <QTextDocument>
#include <QUrl>

namespace geocover::report {
namespace {

void commit(QSaveFile& file, const QString& path) {
    if (!file.commit())
        throw InputError(
            (path + ": cannot write the report (" + file.errorString() + ")").toStdString());
}

QString dataUri(const QImage& image) {
    QByteArray png;
    QBuffer buffer(&png);
    buffer.open(QIODevice::WriteOnly);
    image.save(&buffer, "PNG");
    return "data:image/png;base64," + QString::fromLatin1(png.toBase64());
}

} // namespace

void writeReportPdf(const ReportData& report, const QString& path) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        throw InputError(
            (path + ": cannot write the report (" + file.errorString() + ")").toStdString());
    QTextDocument document;
    // No ligatures: pdftotext (and a reader copying a hash) must get "ff", not "ﬀ".
    QFont font = document.defaultFont();
    font.setStyleStrategy(QFont::PreferNoShaping);
    document.setDefaultFont(font);
    for (const std::vector<ReportImage>* images : {&report.views, &report.plots})
        for (const ReportImage& im : *images)
            document.addResource(QTextDocument::ImageResource, QUrl(im.name), im.image);
    document.setHtml(reportXhtml(
        report, [](const ReportImage& im) { return im.name; }, false));
    QPdfWriter writer(&file);
    writer.setPageSize(QPageSize(QPageSize::A4));
    writer.setResolution(300);
    writer.setTitle("GeoCover inspection plan report");
    writer.setCreator("GeoCover " + report.context.programVersion);
    document.print(&writer);
    commit(file, path);
}

void writeReportHtml(const ReportData& report, const QString& path) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        throw InputError(
            (path + ": cannot write the report (" + file.errorString() + ")").toStdString());
    file.write(reportXhtml(
                   report, [](const ReportImage& im) { return dataUri(im.image); }, true)
                   .toUtf8());
    commit(file, path);
}

} // namespace geocover::report
