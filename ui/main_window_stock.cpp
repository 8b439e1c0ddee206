// The stock (issue 16 item 10): Program ▸ Stock… and the stock box in the 3D view, placed by
// the analysed program's work frame.

#include "ui/analysis.h"
#include "ui/main_window.h"
#include "ui/program_document.h"
#include "ui/program_session.h"
#include "ui/settings/stock_dialog.h"
#include "ui/view3d/machine_view3d.h"

#include <QStatusBar>

namespace hexamill::ui {

void MainWindow::showStock(const AnalysisResult &result)
{
    m_view->setStock(result.stock, result.stockFrame);
}

void MainWindow::clearStock()
{
    m_view->setStock(std::nullopt, {});
}

void MainWindow::editStock()
{
    const std::shared_ptr<const AnalysisResult> result = m_session->result();
    StockDialog d(m_session->programStock(), result ? result->stock : std::nullopt,
                  result ? result->stockSource : validate::StockSource::None,
                  m_view->stockFixtureHeightMm(), this);
    if (d.exec() != QDialog::Accepted)
        return;
    setProgramStock(d.stock());
}

void MainWindow::setProgramStock(const std::optional<validate::StockBox> &stock)
{
    m_session->setProgramStock(stock);
    statusBar()->showMessage(
        stock ? (m_document->filePath().isEmpty()
                     ? tr("Stock set for this program (not saved: not stored).")
                     : tr("Stock stored with %1.").arg(m_document->displayName()))
              : tr("Stock from the program."),
        6000);
    startAnalysis();
}

} // namespace hexamill::ui
