// Writes the shown plan as a motion file, CSV or glTF scene off the GUI thread: a long script's
// glTF export runs the forward kinematics for every sample, which takes far more than a frame.
#pragma once

#include "model/project.h"
#include "planner/plan.h"

#include <QObject>
#include <QString>

#include <memory>

class QThread;

namespace bs::widgets {

enum class MotionFormat
{
    Motion,
    Csv,
    Gltf
};

//! What one export needs: copies, so the document may change while it runs.
struct MotionExportRequest
{
    Project project;
    QString projectPath; //!< where the project lives (scene paths are relative to it); may be ""
    std::shared_ptr<const planner::PlanInput> input;
    std::shared_ptr<const planner::PlanResult> result;
    MotionFormat format = MotionFormat::Motion;
    double rateHz = 100.0;
    QString outputPath;
};

//! The export itself (also usable without a thread): true and a line saying what was written,
//! or false and one line naming the file and the problem. Nothing half-written is ever left.
bool exportMotion(const MotionExportRequest &request, QString *message);

class MotionExporter : public QObject
{
    Q_OBJECT
public:
    explicit MotionExporter(QObject *parent = nullptr);
    ~MotionExporter() override;

    bool isRunning() const { return m_thread != nullptr; }
    //! Starts the export on a worker thread; finished() follows on this object's thread.
    void start(const MotionExportRequest &request);

signals:
    void finished(bool ok, const QString &message);

private:
    QThread *m_thread = nullptr;
};

} // namespace bs::widgets
