#include "gui/task_progress.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QToolButton>

namespace geocover::gui {

TaskProgress::TaskProgress(QWidget* parent)
    : QWidget(parent), m_label(new QLabel(this)), m_bar(new QProgressBar(this)),
      m_cancelButton(new QToolButton(this)) {
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_label);
    layout->addWidget(m_bar);
    layout->addWidget(m_cancelButton);
    m_bar->setMaximumWidth(180);
    m_bar->setRange(0, 1000);
    m_bar->setTextVisible(false);
    m_cancelButton->setText(tr("Cancel"));
    m_cancelButton->setToolTip(tr("Stop the running task"));
    m_cancelButton->setObjectName("cancelTask");
    connect(m_cancelButton, &QToolButton::clicked, this, &TaskProgress::cancel);
    hide();
}

void TaskProgress::begin(const QString& title, std::function<void()> cancel) {
    m_title = title;
    m_cancel = std::move(cancel);
    m_running = true;
    m_label->setText(title);
    m_cancelButton->setEnabled(true);
    setProgress(-1.0);
    show();
}

void TaskProgress::setProgress(double fraction, const QString& detail) {
    if (fraction < 0.0) {
        m_bar->setRange(0, 0); // busy indicator
    } else {
        m_bar->setRange(0, 1000);
        m_bar->setValue(static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 1000.0));
    }
    m_label->setText(detail.isEmpty() ? m_title : tr("%1 — %2").arg(m_title, detail));
}

void TaskProgress::finish() {
    m_running = false;
    m_cancel = nullptr;
    hide();
}

void TaskProgress::cancel() {
    if (!m_running || !m_cancel)
        return;
    m_cancelButton->setEnabled(false);
    m_label->setText(tr("%1 — cancelling…").arg(m_title));
    m_cancel();
}

} // namespace geocover::gui
