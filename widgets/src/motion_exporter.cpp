#include "widgets/motion_exporter.h"

#include "model/gltf_export.h"
#include "model/motion_file.h"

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

bool exportMotion(const MotionExportRequest &request, QString *message)
{
    QString error;
    std::optional<MotionScene> scene;
    if (!resolveMotionScene(request.project, request.projectPath, QString(), scene, &error)) {
        *message = error;
        return false;
    }
    if (request.format == MotionFormat::Gltf && !scene) {
        *message = ExportText::tr("A glTF export needs a scene: this project links none.");
        return false;
    }
    const QString source =
        request.projectPath.isEmpty() ? request.project.name : request.projectPath;
    const std::optional<Motion> motion = buildMotion(
        request.project, *request.input, *request.result, request.rateHz, scene, source, &error);
    if (!motion) {
        *message = error;
        return false;
    }
    const QString &path = request.outputPath;
    bool ok = false;
    switch (request.format) {
    case MotionFormat::Motion:
        ok = writeFileAtomically(path, serializeMotion(*motion, path), &error);
        break;
    case MotionFormat::Csv:
        ok = writeFileAtomically(path, serializeMotionCsv(*motion, path), &error);
        break;
    case MotionFormat::Gltf:
        ok = exportGltf(*motion, path, &error);
        break;
    }
    if (!ok) {
        *message = error;
        return false;
    }
    *message =
        QCoreApplication::translate("bs::widgets::Export", "Wrote %n samples at %1 Hz to %2.",
                                    nullptr, static_cast<int>(motion->samples.size()))
            .arg(QString::number(motion->rateHz), path);
    return true;
}

MotionExporter::MotionExporter(QObject *parent)
    : QObject(parent)
{}

MotionExporter::~MotionExporter()
{
    if (m_thread) {
        m_thread->wait();
        delete m_thread;
    }
}

void MotionExporter::start(const MotionExportRequest &request)
{
    if (m_thread)
        return;
    QPointer<MotionExporter> self(this);
    m_thread = QThread::create([self, request] {
        QString message;
        const bool ok = exportMotion(request, &message);
        QMetaObject::invokeMethod(
            self,
            [self, ok, message] {
                if (!self)
                    return;
                self->m_thread->wait();
                self->m_thread->deleteLater();
                self->m_thread = nullptr;
                emit self->finished(ok, message);
            },
            Qt::QueuedConnection);
    });
    m_thread->start();
}

} // namespace bs::widgets
