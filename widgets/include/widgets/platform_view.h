// The platform in 3D at the cursor time (Qt Quick 3D in a QQuickWidget, docs/architecture.md):
// the base and top hexagons at the project's geometry, the six cylinders coloured by how close
// each is to its stroke, speed or acceleration limit at that moment, the treadmill deck and, when
// the project links a VR scene, the scene's platform node mesh riding on the top plate. Orbit
// (left drag), zoom (wheel), reset (double click) and the standard views. Where the platform
// cannot draw OpenGL (Qt's offscreen platform) it shows a one-line placeholder instead.
#pragma once

#include "planner/forward_kinematics.h"
#include "planner/spline.h"
#include "planner/types.h"

#include <QImage>
#include <QWidget>

#include <memory>
#include <optional>

class QLabel;
class QQuickWidget;

namespace bs::widgets {

class PlatformView : public QWidget
{
    Q_OBJECT

public:
    //! How close a cylinder may come to a limit before it is drawn in the caution colour, and
    //! in the warning colour (fractions of the limit, see limitUse()).
    static constexpr double kCautionUse = 0.8;
    static constexpr double kWarningUse = 0.98;

    enum class View
    {
        Perspective, //!< the default: from the front left, above
        Front,
        Side,
        Top
    };

    explicit PlatformView(QWidget *parent = nullptr);
    ~PlatformView() override;

    //! Whether 3D can be drawn here (an OpenGL context can be made on this platform).
    static bool canRender3D();
    //! True when the 3D scene is shown, false for the placeholder.
    bool isRendering() const;
    //! The placeholder's line ("" while rendering).
    QString placeholderText() const;

    //! The platform and the limits the colours are measured against (those the charts draw).
    void setPlatform(const planner::Geometry &geometry, const planner::Limits &limits);
    //! The planned motion and its pose track; null: none (the platform stands at home).
    void setMotion(std::shared_ptr<const planner::JointSpline> spline,
                   std::shared_ptr<const planner::PoseTrack> track);
    //! The cursor time [s]: the pose, the cylinders and their colours at that moment.
    void setTime(double seconds);
    double time() const { return m_time; }
    //! The linked scene (an absolute path) and its platform node; an empty path: none. Read on
    //! a worker thread (Assimp); sceneLoaded() follows.
    void setScene(const QString &path, const QString &platformNode);
    //! A scene is being read.
    bool isLoadingScene() const;

    void setView(View view);
    //! Back to the default view and distance.
    void resetView();

    //! At the cursor time: the platform pose (home without a motion).
    planner::Pose pose() const { return m_pose; }
    //! At the cursor time, per cylinder: the largest of |L - mid-stroke| / half-stroke,
    //! |v| / v_max and |a| / a_max (1 at a limit).
    planner::CylinderValues limitUse() const { return m_use; }
    //! The colour of a cylinder whose limit use is `use`.
    static QColor colourForUse(double use);
    //! The line under the view: the time and the pose at the cursor.
    QString caption() const;

    //! Marks the motion shown as no longer matching the document: `reason` in red over the view
    //! (as over the charts); an empty reason shows it as current again.
    void setOutOfDate(const QString &reason);
    QString outOfDateReason() const;

    //! The frame as drawn now (a null image when not rendering).
    QImage grabView();

signals:
    //! A scene was read (ok) or could not be (the message names the file and the reason).
    void sceneLoaded(bool ok, const QString &message);

protected:
    void changeEvent(QEvent *event) override;

private:
    struct Private;
    std::unique_ptr<Private> d;
    double m_time = 0.0;
    planner::Pose m_pose;
    planner::CylinderValues m_use{};
};

} // namespace bs::widgets
