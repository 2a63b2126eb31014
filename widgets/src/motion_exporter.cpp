#include "widgets/motion_exporter.h"

#include "gui_handover.h"

#include <QCoreApplication>
#include <QPointer>
#include <QThread>

namespace bs::widgets {

namespace {
//! Translation context of the export's messages (lupdate reads Q_DECLARE_TR_FUNCTIONS).
struct ExportText
{
    Q_DECLARE_TR_FUNCTIONS(bs::widgets::Export)
};
} // namespace

MotionExporter::MotionExporter(QObject *parent)
    : QObject(parent)
{}

MotionExporter::~MotionExporter()
{
    if (m_thread) {
        m_cancel = true;
        m_thread->wait();
        delete m_thread;
    }
}

void MotionExporter::cancel()
{
    m_cancel = true;
}

void MotionExporter::start(ExportRequest request)
{
    if (m_thread)
        return;
    m_cancel = false;
    request.cancel = &m_cancel;
    QPointer<MotionExporter> self(this);
    m_thread = QThread::create([self, request] {
        const ExportResult result = exportPlan(request); // never throws
        const QString message =
            result.ok ? ExportText::tr("Wrote %n samples at %1 Hz to %2.", nullptr,
                                       static_cast<int>(result.samples))
                            .arg(QString::number(result.rateHz), request.target.outputPath)
                      : result.message;
        detail::postToGui([self, ok = result.ok, cancelled = result.cancelled, message] {
            if (!self)
                return;
            self->m_thread->wait();
            self->m_thread->deleteLater();
            self->m_thread = nullptr;
            emit self->finished(ok, cancelled, message);
        });
    });
    m_thread->start();
}

} // namespace bs::widgets
