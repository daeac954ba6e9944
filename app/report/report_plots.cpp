#include "report/report_plots.h"

#include <QPainter>
#include <algorithm>
#include <numeric>

namespace geocover::report {

QImage barChart(const QString& title, const QStringList& labels, const std::vector<double>& values,
                const QColor& colour) {
    const QSize size(1200, 560);
    const QRectF plot(110, 70, size.width() - 140, size.height() - 170);
    QImage image(size, QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing, true);
    QFont font = painter.font();
    font.setPixelSize(24);
    painter.setFont(font);
    painter.drawText(QRectF(0, 10, size.width(), 40), Qt::AlignCenter, title);
    font.setPixelSize(18);
    painter.setFont(font);

    const double total = std::accumulate(values.begin(), values.end(), 0.0);
    double top = 0.0;
    for (double v : values)
        top = std::max(top, total > 0 ? 100.0 * v / total : 0.0);
    top = std::max(10.0, std::ceil(top / 10.0) * 10.0);
    painter.setPen(QColor(200, 200, 200));
    for (int tick = 0; tick <= 5; ++tick) {
        const double y = plot.bottom() - plot.height() * tick / 5.0;
        painter.drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
        painter.setPen(Qt::black);
        painter.drawText(QRectF(0, y - 12, plot.left() - 10, 24), Qt::AlignRight | Qt::AlignVCenter,
                         QString::number(top * tick / 5.0, 'f', 0) + " %");
        painter.setPen(QColor(200, 200, 200));
    }
    const double slot = plot.width() / std::max<std::size_t>(values.size(), 1);
    for (std::size_t k = 0; k < values.size(); ++k) {
        const double share = total > 0 ? 100.0 * values[k] / total : 0.0;
        const double h = plot.height() * share / top;
        const QRectF bar(plot.left() + slot * static_cast<double>(k) + slot * 0.1,
                         plot.bottom() - h, slot * 0.8, h);
        painter.fillRect(bar, colour);
        painter.setPen(Qt::black);
        if (static_cast<qsizetype>(k) < labels.size()) {
            painter.save();
            painter.translate(bar.center().x(), plot.bottom() + 8);
            painter.rotate(values.size() > 8 ? 45 : 0);
            painter.drawText(QRectF(-60, 0, 120, 24), Qt::AlignHCenter | Qt::AlignTop,
                             labels[static_cast<qsizetype>(k)]);
            painter.restore();
        }
    }
    painter.setPen(QPen(Qt::black, 2));
    painter.drawLine(plot.bottomLeft(), plot.bottomRight());
    painter.drawLine(plot.bottomLeft(), plot.topLeft());
    return image;
}

} // namespace geocover::report
