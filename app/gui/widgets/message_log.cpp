#include "message_log.h"

#include <QApplication>
#include <QDateTime>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QPointer>
#include <QPushButton>
#include <QStyle>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <mutex>

namespace geocover::gui {

namespace {

using Level = MessageLog::Level;

constexpr int kLevelRole = Qt::UserRole;

// The process-wide Qt message handler state. The handler runs on any thread, so the log it
// feeds is read under the mutex and reached only through a queued invocation. Recursive: a
// warning raised while queueing comes back into the handler on the same thread.
std::recursive_mutex g_handlerMutex;
MessageLog* g_handlerLog = nullptr;
QtMessageHandler g_previousHandler = nullptr;
bool g_handlerInstalled = false;
thread_local bool t_inHandler = false;

void routeQtMessage(QtMsgType type, const QMessageLogContext& context, const QString& message) {
    QtMessageHandler previous = nullptr;
    {
        const std::lock_guard lock(g_handlerMutex);
        previous = g_previousHandler;
        const bool logged = type == QtWarningMsg || type == QtCriticalMsg;
        if (g_handlerLog && logged && !t_inHandler) {
            t_inHandler = true; // such a warning is passed on, not logged (no loop)
            const Level level = type == QtCriticalMsg ? Level::Error : Level::Warning;
            QMetaObject::invokeMethod(
                g_handlerLog, [log = g_handlerLog, level, message] { log->append(level, message); },
                Qt::QueuedConnection);
            t_inHandler = false;
        }
    }
    if (previous)
        previous(type, context, message);
    else if (type == QtFatalMsg)
        abort();
}

const char* levelName(Level level) {
    switch (level) {
    case Level::Info:
        return "info";
    case Level::Warning:
        return "warning";
    case Level::Error:
        return "error";
    }
    return "";
}

QIcon levelIcon(const QStyle* style, Level level) {
    switch (level) {
    case Level::Info:
        return style->standardIcon(QStyle::SP_MessageBoxInformation);
    case Level::Warning:
        return style->standardIcon(QStyle::SP_MessageBoxWarning);
    case Level::Error:
        return style->standardIcon(QStyle::SP_MessageBoxCritical);
    }
    return {};
}

} // namespace

MessageLog::MessageLog(QWidget* parent)
    : QWidget(parent)
    , m_view(new QTreeWidget(this))
    , m_clear(new QPushButton(this)) {
    m_view->setObjectName(QStringLiteral("messages"));
    m_view->setColumnCount(2);
    m_view->setHeaderLabels({tr("Time"), tr("Message")});
    m_view->setRootIsDecorated(false);
    m_view->setUniformRowHeights(true);
    m_view->setSelectionMode(QAbstractItemView::ExtendedSelection);
    m_view->setEditTriggers(QAbstractItemView::NoEditTriggers);
    // A fixed time column: ResizeToContents would measure every line on every append.
    m_view->header()->setSectionResizeMode(0, QHeaderView::Interactive);
    m_view->header()->resizeSection(
        0, m_view->fontMetrics().horizontalAdvance(QStringLiteral("88:88:88")) + 24);
    m_view->header()->setStretchLastSection(true);
    m_clear->setObjectName(QStringLiteral("clearLog"));
    m_clear->setText(tr("Clear"));
    connect(m_clear, &QPushButton::clicked, this, &MessageLog::clear);

    auto* buttons = new QHBoxLayout;
    buttons->addStretch();
    buttons->addWidget(m_clear);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_view);
    layout->addLayout(buttons);
}

MessageLog::~MessageLog() {
    uninstallQtMessageHandler();
}

int MessageLog::count(Level level) const {
    return m_counts[static_cast<std::size_t>(level)];
}

QStringList MessageLog::lines() const {
    QStringList result;
    for (int i = 0; i < m_view->topLevelItemCount(); ++i) {
        const QTreeWidgetItem* item = m_view->topLevelItem(i);
        const auto level = static_cast<Level>(item->data(0, kLevelRole).toInt());
        result << QStringLiteral("%1 %2 %3")
                      .arg(item->text(0), QLatin1String(levelName(level)), item->text(1));
    }
    return result;
}

void MessageLog::append(Level level, const QString& text) {
    auto* item = new QTreeWidgetItem;
    item->setText(0, QTime::currentTime().toString(QStringLiteral("HH:mm:ss")));
    item->setData(0, kLevelRole, static_cast<int>(level));
    item->setText(1, text);
    item->setToolTip(1, text);
    item->setIcon(1, levelIcon(style(), level));
    if (level != Level::Info) {
        const QColor colour =
            level == Level::Error ? QColor(0xc6, 0x28, 0x28) : QColor(0xb2, 0x6a, 0x00);
        item->setForeground(1, colour);
    }
    while (m_view->topLevelItemCount() >= kMaxLines) {
        QTreeWidgetItem* oldest = m_view->takeTopLevelItem(0);
        --m_counts[static_cast<std::size_t>(oldest->data(0, kLevelRole).toInt())];
        delete oldest;
    }
    m_view->addTopLevelItem(item);
    ++m_counts[static_cast<std::size_t>(level)];
    if (!m_scrollPending && m_view->isVisible()) {
        // Once per burst of lines, after they are in: scrolling lays the view out.
        m_scrollPending = true;
        QMetaObject::invokeMethod(
            this,
            [this] {
                m_scrollPending = false;
                m_view->scrollToBottom();
            },
            Qt::QueuedConnection);
    }
    emit appended(level, text);
}

void MessageLog::clear() {
    m_view->clear();
    m_counts = {};
}

void MessageLog::installQtMessageHandler() {
    const std::lock_guard lock(g_handlerMutex);
    g_handlerLog = this;
    if (!g_handlerInstalled) {
        g_previousHandler = qInstallMessageHandler(routeQtMessage);
        g_handlerInstalled = true;
    }
}

void MessageLog::uninstallQtMessageHandler() {
    const std::lock_guard lock(g_handlerMutex);
    if (g_handlerLog != this)
        return;
    g_handlerLog = nullptr;
    // Put the previous handler back only if nobody installed one on top of ours; otherwise
    // ours stays in their chain as a plain pass-through.
    const QtMessageHandler current = qInstallMessageHandler(g_previousHandler);
    if (current != routeQtMessage) {
        qInstallMessageHandler(current);
        return;
    }
    g_handlerInstalled = false;
    g_previousHandler = nullptr;
}

} // namespace geocover::gui
