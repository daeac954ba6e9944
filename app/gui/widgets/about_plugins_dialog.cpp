#include "about_plugins_dialog.h"

#include "host/plugin_manager.h"

#include <QApplication>
#include <QDialogButtonBox>
#include <QDir>
#include <QHeaderView>
#include <QLabel>
#include <QStyle>
#include <QTableWidget>
#include <QVBoxLayout>

namespace geocover::gui {

namespace {

using State = host::PluginRecord::State;

QTableWidgetItem* cell(const QString& text) {
    auto* item = new QTableWidgetItem(text);
    item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    item->setToolTip(text);
    return item;
}

void addRecord(QTableWidget* table, int row, const host::PluginRecord& record) {
    const QString name =
        record.meta.displayName.isEmpty() ? record.meta.id : record.meta.displayName;
    const QString texts[AboutPluginsDialog::ColumnCount] = {
        record.meta.id,
        name,
        record.meta.kind,
        record.meta.version,
        host::pluginStateName(record.state),
        record.error,
        QDir::toNativeSeparators(record.file)};
    for (int column = 0; column < AboutPluginsDialog::ColumnCount; ++column)
        table->setItem(row, column, cell(texts[column]));
    table->item(row, AboutPluginsDialog::NameColumn)->setToolTip(record.meta.description);
    if (record.state == State::Loaded)
        return;
    // Refused, broken and duplicate plugins stand out: that row is why a feature is missing.
    const bool failed = record.state == State::Failed || record.state == State::Invalid;
    const QColor colour = failed ? QColor(0xc6, 0x28, 0x28) : QColor(0xb2, 0x6a, 0x00);
    for (int column = 0; column < AboutPluginsDialog::ColumnCount; ++column)
        table->item(row, column)->setForeground(colour);
    const QStyle* style = table->style();
    table->item(row, AboutPluginsDialog::StateColumn)
        ->setIcon(style->standardIcon(failed ? QStyle::SP_MessageBoxCritical
                                             : QStyle::SP_MessageBoxWarning));
}

} // namespace

AboutPluginsDialog::AboutPluginsDialog(const host::PluginManager& plugins, QWidget* parent)
    : QDialog(parent)
    , m_table(new QTableWidget(this)) {
    setWindowTitle(tr("About Plugins"));
    const std::vector<host::PluginRecord>& records = plugins.plugins();
    m_table->setObjectName(QStringLiteral("plugins"));
    m_table->setColumnCount(ColumnCount);
    m_table->setRowCount(static_cast<int>(records.size()));
    m_table->setHorizontalHeaderLabels(
        {tr("Id"), tr("Name"), tr("Kind"), tr("Version"), tr("State"), tr("Error"), tr("File")});
    m_table->verticalHeader()->setVisible(false);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setWordWrap(false);
    int loaded = 0;
    for (std::size_t i = 0; i < records.size(); ++i) {
        addRecord(m_table, static_cast<int>(i), records[i]);
        loaded += records[i].state == State::Loaded ? 1 : 0;
    }
    m_table->resizeColumnsToContents();
    m_table->horizontalHeader()->setStretchLastSection(true);

    const int notLoaded = static_cast<int>(records.size()) - loaded;
    auto* summary = new QLabel(this);
    summary->setObjectName(QStringLiteral("summary"));
    summary->setText(notLoaded == 0
                         ? tr("%n plugin(s) loaded.", nullptr, loaded)
                         : tr("Plugins: %1 loaded, %2 not loaded.").arg(loaded).arg(notLoaded));
    QStringList folders;
    for (const QString& path : plugins.searchPaths())
        folders << QDir::toNativeSeparators(path);
    auto* paths = new QLabel(tr("Searched: %1").arg(folders.join(QStringLiteral("; "))), this);
    paths->setObjectName(QStringLiteral("searchPaths"));
    paths->setWordWrap(true);
    paths->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(summary);
    layout->addWidget(m_table);
    layout->addWidget(paths);
    layout->addWidget(buttons);
    resize(900, 360);
}

} // namespace geocover::gui
