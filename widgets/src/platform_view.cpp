#include "widgets/platform_view.h"

#include "gui_handover.h"

#include "model/scene_mesh.h"
#include "planner/kinematics.h"
#include "platform_scene.h"

#include <QAction>
#include <QEvent>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QPointer>
#include <QQmlContext>
#include <QQuick3D>
#include <QQuickWidget>
#include <QThread>
#include <QToolButton>
#include <QVBoxLayout>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

namespace bs::widgets {

namespace {

//! The caption as shown: its parts (time, position, orientation; two spaces apart in every
//! language) on lines of their own, so that a pair never breaks and the layout never moves.
QString captionLines(QString caption)
{
    return caption.replace(QStringLiteral("  "), QStringLiteral("\n"));
}

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

//! Where the camera looks from: around the target (azimuth from +x towards +y, elevation above
//! the floor, both in degrees) at a distance [mm].
struct Orbit
{
    double azimuth = 135.0;
    double elevation = 22.0;
    double distance = 1.0;
};

Orbit standardOrbit(PlatformView::View view, double distance)
{
    switch (view) {
    // Front and side from a little above, so that the floor shows as a floor.
    case PlatformView::View::Front: // from in front of the trainee, who faces +y
        return {90.0, 8.0, distance};
    case PlatformView::View::Side: // from the trainee's right (+x)
        return {0.0, 8.0, distance};
    case PlatformView::View::Top: // from above, +y (forward) up the screen
        return {-90.0, 90.0, distance};
    case PlatformView::View::Perspective:
        break;
    }
    return {135.0, 22.0, distance};
}

QVector3D toVector(const Eigen::Vector3d &v)
{
    return QVector3D(float(v.x()), float(v.y()), float(v.z()));
}

} // namespace

struct PlatformView::Private
{
    PlatformView *q = nullptr;
    planner::Geometry geometry = planner::Geometry::semiRegular(656.0, 328.0, 450.0, 5.237, 10.686);
    planner::Limits limits;
    std::shared_ptr<const planner::JointSpline> spline;
    std::shared_ptr<const planner::PoseTrack> track;

    PlatformScene scene;
    QQuickWidget *quick = nullptr;
    QLabel *placeholder = nullptr;
    QLabel *caption = nullptr;
    QLabel *outOfDate = nullptr; //!< the reason, while the motion shown is out of date
    QWidget *buttons = nullptr;
    QList<QAction *> viewActions;

    Orbit orbit;
    QPointF dragFrom;
    bool dragging = false;

    quint64 sceneGeneration = 0;
    quint64 shownSceneGeneration = 0;
    detail::Workers workers; //!< scene reads

    double defaultDistance() const;
    QVector3D target() const;
    void updateCamera();
    void updatePlatform(); // the plates, the deck, the floor, after setPlatform()
    void updatePose();     // the pose, the legs and their colours, at q->m_time
    void applyMesh(quint64 generation, const std::optional<SceneMesh> &mesh, const QString &path,
                   const QString &error);
    bool eventFilter(QEvent *event);
    void retranslate();
};

void PlatformView::Private::retranslate()
{
    const QString texts[] = {PlatformView::tr("Front"), PlatformView::tr("Side"),
                             PlatformView::tr("Top"), PlatformView::tr("3D"),
                             PlatformView::tr("Reset view")};
    const QString tips[] = {
        PlatformView::tr("The platform from the front, facing the trainee"),
        PlatformView::tr("The platform from the trainee's right"),
        PlatformView::tr("The platform from above, forward up"),
        PlatformView::tr("The platform from the front left, above"),
        PlatformView::tr("Back to the default view and distance (or double-click the view)")};
    for (int i = 0; i < 5; ++i) {
        viewActions[i]->setText(texts[i]);
        viewActions[i]->setToolTip(tips[i]);
    }
    if (quick)
        quick->setToolTip(
            PlatformView::tr("Drag to turn the view, scroll to zoom, double-click to reset"));
    if (placeholder)
        placeholder->setText(
            PlatformView::tr("3D view needs OpenGL, which this display does not offer."));
}

double PlatformView::Private::defaultDistance() const
{
    double reach = 0.0;
    for (const auto &b : geometry.baseJoints)
        reach = std::max(reach, b.head<2>().norm());
    return std::max(3.6 * reach, 3.0 * geometry.homeHeight);
}

QVector3D PlatformView::Private::target() const
{
    return QVector3D(0, 0, float(0.45 * geometry.homeHeight));
}

void PlatformView::Private::updateCamera()
{
    const double az = orbit.azimuth / kDegPerRad, el = orbit.elevation / kDegPerRad;
    // The camera's axes in the platform frame: it looks down -z_c at the target, x_c is the
    // horizontal tangent of the orbit (right on the screen), so that the top view has no
    // singularity.
    const QVector3D zc(float(std::cos(el) * std::cos(az)), float(std::cos(el) * std::sin(az)),
                       float(std::sin(el)));
    const QVector3D xc(float(-std::sin(az)), float(std::cos(az)), 0.0f);
    const QVector3D yc = QVector3D::crossProduct(zc, xc);
    scene.cameraPosition = target() + zc * float(orbit.distance);
    scene.cameraRotation = QQuaternion::fromAxes(xc, yc, zc);
    emit scene.changed();
}

void PlatformView::Private::updatePlatform()
{
    double baseReach = 0.0, topReach = 0.0;
    std::array<QVector3D, 6> base, top;
    for (int i = 0; i < planner::kCylinders; ++i) {
        base[i] = toVector(geometry.baseJoints[i]);
        top[i] = toVector(geometry.platformJoints[i]);
        baseReach = std::max(baseReach, geometry.baseJoints[i].head<2>().norm());
        topReach = std::max(topReach, geometry.platformJoints[i].head<2>().norm());
    }
    // The joints in angular order round the centre, so that the outline is convex.
    const auto byAngle = [](const QVector3D &a, const QVector3D &b) {
        return std::atan2(a.y(), a.x()) < std::atan2(b.y(), b.x());
    };
    std::sort(base.begin(), base.end(), byAngle);
    std::sort(top.begin(), top.end(), byAngle);
    const auto plate = float(0.07 * topReach);
    setSlab(scene.basePlate, base, -float(0.05 * baseReach), 0.0f);
    setSlab(scene.topPlate, top, -plate, 0.0f);
    // A treadmill deck on the top plate, longer along y (the walking direction), the plate's
    // corners (the joints) showing beside it.
    scene.deckSize =
        QVector3D(float(0.95 * topReach), float(1.8 * topReach), float(0.07 * topReach));
    scene.floorZ = -float(0.05 * baseReach) - 1.0f;
    scene.floorSize = float(6.0 * baseReach);
    setGrid(scene.grid, scene.floorSize / 2, 250.0f, scene.floorZ);
    const auto joint = float(0.055 * topReach) / 50.0f;
    scene.jointScale = QVector3D(joint, joint, joint);
}

void PlatformView::Private::updatePose()
{
    const double t = spline ? std::clamp(q->m_time, 0.0, spline->totalTime()) : 0.0;
    planner::CylinderValues lengths, speeds{}, accelerations{};
    if (spline && !spline->empty()) {
        const planner::JointSpline::Sample s = spline->evaluate(t);
        lengths = s.position;
        speeds = s.velocity;
        accelerations = s.acceleration;
        // The exact pose at t (planner::poseAt: the forward kinematics of the lengths from the
        // track's sample at or before t); before the track is there, from the pose shown last.
        const std::optional<planner::Pose> pose =
            track && !track->empty() ? planner::poseAt(*track, geometry, *spline, t)
                                     : planner::forwardKinematics(geometry, lengths, q->m_pose);
        if (pose)
            q->m_pose = *pose;
    } else {
        q->m_pose = planner::Pose{};
        lengths = planner::legLengths(geometry, q->m_pose);
    }
    const double mid = 0.5 * (limits.strokeMin + limits.strokeMax);
    const double half = 0.5 * (limits.strokeMax - limits.strokeMin);
    for (int i = 0; i < planner::kCylinders; ++i) {
        double use = half > 0 ? std::abs(lengths[i] - mid) / half : 0.0;
        if (limits.velocity[i] > 0)
            use = std::max(use, std::abs(speeds[i]) / limits.velocity[i]);
        if (limits.acceleration[i] > 0)
            use = std::max(use, std::abs(accelerations[i]) / limits.acceleration[i]);
        q->m_use[i] = use;
    }

    const planner::Pose &p = q->m_pose;
    const Eigen::Matrix3d r = planner::rotation(p);
    const Eigen::Vector3d origin(p.x, p.y, geometry.homeHeight + p.z);
    scene.topPosition = toVector(origin);
    QMatrix3x3 m;
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col)
            m(row, col) = float(r(row, col));
    scene.topRotation = QQuaternion::fromRotationMatrix(m);
    double topReach = 0.0;
    for (const auto &pj : geometry.platformJoints)
        topReach = std::max(topReach, pj.head<2>().norm());
    const auto radius = float(0.085 * topReach);
    const auto legs = planner::legVectors(geometry, p); // eq. (1), (3)
    QVariantList list;
    for (int i = 0; i < planner::kCylinders; ++i) {
        const QVector3D b = toVector(geometry.baseJoints[i]);
        const QVector3D leg = toVector(legs[i]);
        const float length = leg.length();
        QVariantMap item;
        item[QStringLiteral("base")] = b;
        item[QStringLiteral("top")] = b + leg;
        item[QStringLiteral("position")] = b + 0.5f * leg;
        // The built-in #Cylinder: 100 units along y, radius 50, centred.
        item[QStringLiteral("rotation")] =
            QQuaternion::rotationTo(QVector3D(0, 1, 0), leg.normalized());
        item[QStringLiteral("scale")] = QVector3D(radius / 50, length / 100, radius / 50);
        item[QStringLiteral("colour")] = colourForUse(q->m_use[i]);
        list.append(item);
    }
    scene.legs = list;
    emit scene.changed();
    if (caption)
        caption->setText(captionLines(q->caption()));
}

void PlatformView::Private::applyMesh(quint64 generation, const std::optional<SceneMesh> &mesh,
                                      const QString &path, const QString &error)
{
    if (generation != sceneGeneration)
        return; // another scene was asked for since
    shownSceneGeneration = generation;
    if (mesh)
        scene.sceneMesh.setTriangles(mesh->positions, mesh->normals, mesh->colours, mesh->indices);
    else
        scene.sceneMesh.setEmpty();
    scene.hasSceneMesh = mesh && !mesh->empty();
    emit scene.changed();
    if (mesh)
        emit q->sceneLoaded(true, PlatformView::tr("Scene %1 shown on the platform").arg(path));
    else
        emit q->sceneLoaded(false, error);
}

bool PlatformView::Private::eventFilter(QEvent *event)
{
    switch (event->type()) {
    case QEvent::MouseButtonPress: {
        auto *e = static_cast<QMouseEvent *>(event);
        if (e->button() != Qt::LeftButton)
            return false;
        dragging = true;
        dragFrom = e->position();
        return true;
    }
    case QEvent::MouseMove: {
        auto *e = static_cast<QMouseEvent *>(event);
        if (!dragging || !(e->buttons() & Qt::LeftButton))
            return false;
        const QPointF delta = e->position() - dragFrom;
        dragFrom = e->position();
        orbit.azimuth -= 0.4 * delta.x();
        orbit.elevation = std::clamp(orbit.elevation + 0.4 * delta.y(), -10.0, 90.0);
        updateCamera();
        return true;
    }
    case QEvent::MouseButtonRelease:
        dragging = false;
        return static_cast<QMouseEvent *>(event)->button() == Qt::LeftButton;
    case QEvent::MouseButtonDblClick:
        if (static_cast<QMouseEvent *>(event)->button() != Qt::LeftButton)
            return false;
        q->resetView();
        return true;
    case QEvent::Wheel: {
        const double steps = static_cast<QWheelEvent *>(event)->angleDelta().y() / 120.0;
        const double base = defaultDistance();
        orbit.distance = std::clamp(orbit.distance * std::pow(0.9, steps), 0.3 * base, 8.0 * base);
        updateCamera();
        return true;
    }
    default:
        return false;
    }
}

namespace {

//! Sends the QQuickWidget's mouse events to the view's orbit and zoom.
class MouseFilter : public QObject
{
public:
    MouseFilter(QObject *parent, std::function<bool(QEvent *)> filter)
        : QObject(parent)
        , m_filter(std::move(filter))
    {}
    bool eventFilter(QObject *, QEvent *event) override { return m_filter(event); }

private:
    std::function<bool(QEvent *)> m_filter;
};

} // namespace

PlatformView::PlatformView(QWidget *parent)
    : QWidget(parent)
    , d(std::make_unique<Private>())
{
    d->q = this;
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);

    for (const View view : {View::Front, View::Side, View::Top, View::Perspective}) {
        auto *action = new QAction(this);
        connect(action, &QAction::triggered, this, [this, view] { setView(view); });
        d->viewActions << action;
    }
    auto *reset = new QAction(this);
    connect(reset, &QAction::triggered, this, &PlatformView::resetView);
    d->viewActions << reset;

    d->updatePlatform();
    d->orbit = standardOrbit(View::Perspective, d->defaultDistance());
    d->updateCamera();
    d->updatePose(); // before the QML reads the legs
    if (canRender3D()) {
        d->quick = new QQuickWidget(this);
        d->quick->setFormat(QQuick3D::idealSurfaceFormat());
        d->quick->setResizeMode(QQuickWidget::SizeRootObjectToView);
        d->quick->setMinimumSize(160, 120);
        // QQuickWidget 6.4 has no initial properties: the scene is a context property.
        d->quick->rootContext()->setContextProperty(QStringLiteral("platformScene"), &d->scene);
        d->quick->setSource(QUrl(QStringLiteral("qrc:/bs/platform_view.qml")));
        d->quick->installEventFilter(
            new MouseFilter(this, [this](QEvent *event) { return d->eventFilter(event); }));
        d->quick->setContextMenuPolicy(Qt::ActionsContextMenu);
        d->quick->addActions(d->viewActions);
        layout->addWidget(d->quick, 1);
    } else {
        d->placeholder = new QLabel(this);
        d->placeholder->setWordWrap(true);
        d->placeholder->setAlignment(Qt::AlignCenter);
        layout->addWidget(d->placeholder, 1);
    }

    // The standard views over the view (hidden with the placeholder), the caption under it.
    d->buttons = new QWidget(this);
    auto *buttonRow = new QHBoxLayout(d->buttons);
    buttonRow->setContentsMargins(4, 0, 4, 0);
    buttonRow->setSpacing(2);
    buttonRow->addStretch(1);
    for (QAction *action : std::as_const(d->viewActions)) {
        auto *button = new QToolButton(d->buttons);
        button->setDefaultAction(action);
        button->setAutoRaise(true);
        buttonRow->addWidget(button);
    }
    d->buttons->setVisible(d->quick != nullptr);
    layout->insertWidget(0, d->buttons);
    // Over the view while the plan it shows no longer matches the document.
    d->outOfDate = new QLabel(this);
    d->outOfDate->setObjectName(QStringLiteral("outOfDate"));
    d->outOfDate->setWordWrap(true);
    d->outOfDate->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    d->outOfDate->setStyleSheet(QStringLiteral("color: #a00000; font-weight: bold;"));
    d->outOfDate->setContentsMargins(4, 2, 4, 2);
    d->outOfDate->hide();
    layout->insertWidget(1, d->outOfDate);
    d->caption = new QLabel(this);
    d->caption->setTextInteractionFlags(Qt::TextSelectableByMouse);
    d->caption->setContentsMargins(4, 0, 4, 2);
    // The caption wraps, and its length (which changes with the time) never widens the view or
    // the window around it.
    d->caption->setWordWrap(true);
    d->caption->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    layout->addWidget(d->caption);

    d->retranslate();
    d->caption->setText(captionLines(caption()));
}

PlatformView::~PlatformView()
{
    // The scene's geometries outlive the QML that shows them; a scene read is short.
    delete d->quick;
    d->workers.waitForDone();
}

bool PlatformView::canRender3D()
{
    static const bool can = [] {
        // Qt's offscreen and minimal platforms show no OpenGL widgets (the offscreen one may
        // still make a GLX context when a display is around, but refuses to compose it).
        const QString platform = QGuiApplication::platformName();
        if (platform == QLatin1String("offscreen") || platform == QLatin1String("minimal"))
            return false;
        QOpenGLContext context;
        context.setFormat(QQuick3D::idealSurfaceFormat());
        if (!context.create())
            return false;
        QOffscreenSurface surface;
        surface.setFormat(context.format());
        surface.create();
        if (!surface.isValid() || !context.makeCurrent(&surface))
            return false;
        const bool ok = context.format().majorVersion() >= 3; // Qt Quick 3D needs OpenGL 3.0
        context.doneCurrent();
        return ok;
    }();
    return can;
}

bool PlatformView::isRendering() const
{
    return d->quick != nullptr;
}

QString PlatformView::placeholderText() const
{
    return d->placeholder ? d->placeholder->text() : QString();
}

void PlatformView::setPlatform(const planner::Geometry &geometry, const planner::Limits &limits)
{
    const bool moved = !(geometry == d->geometry);
    d->geometry = geometry;
    d->limits = limits;
    if (moved) {
        d->updatePlatform();
        resetView();
    }
    d->updatePose();
}

void PlatformView::setMotion(std::shared_ptr<const planner::JointSpline> spline,
                             std::shared_ptr<const planner::PoseTrack> track)
{
    d->spline = std::move(spline);
    d->track = std::move(track);
    if (d->track && !d->track->empty())
        m_pose = d->track->poses.front();
    d->updatePose();
}

void PlatformView::setTime(double seconds)
{
    m_time = seconds;
    d->updatePose();
}

void PlatformView::setScene(const QString &path, const QString &platformNode)
{
    const quint64 generation = ++d->sceneGeneration;
    if (path.isEmpty()) {
        d->shownSceneGeneration = generation;
        d->scene.sceneMesh.setEmpty();
        d->scene.hasSceneMesh = false;
        emit d->scene.changed();
        return;
    }
    struct Read
    {
        std::optional<SceneMesh> mesh;
        QString error;
    };
    d->workers.run(
        [path, platformNode] {
            Read read;
            read.mesh = loadSceneMesh(path, platformNode, &read.error);
            return read;
        },
        [this, generation, path](const Read &read) {
            d->applyMesh(generation, read.mesh, path, read.error);
        });
}

bool PlatformView::isLoadingScene() const
{
    return d->shownSceneGeneration != d->sceneGeneration;
}

void PlatformView::setView(View view)
{
    d->orbit = standardOrbit(view, d->orbit.distance);
    d->updateCamera();
}

void PlatformView::resetView()
{
    d->orbit = standardOrbit(View::Perspective, d->defaultDistance());
    d->updateCamera();
}

QColor PlatformView::colourForUse(double use)
{
    // Okabe-Ito bluish green, orange and vermillion: told apart with the common colour-vision
    // deficiencies too (the orange is much lighter than the vermillion).
    if (use >= kWarningUse)
        return QColor(0xD5, 0x5E, 0x00);
    if (use >= kCautionUse)
        return QColor(0xE6, 0x9F, 0x00);
    return QColor(0x00, 0x9E, 0x73);
}

QString PlatformView::caption() const
{
    const QLocale locale;
    // Rounded first, so that what rounds to zero reads "0.00", never "-0.00".
    const auto fixed = [&](double v, int decimals) {
        const double scale = std::pow(10.0, decimals);
        const double rounded = std::round(v * scale) / scale;
        return locale.toString(rounded == 0.0 ? 0.0 : rounded, 'f', decimals);
    };
    const auto mm = [&](double v) { return fixed(v, 1); };
    const auto deg = [&](double v) { return fixed(v * kDegPerRad, 2); };
    return tr("t = %1 s  x %2 y %3 z %4 mm  roll %5 pitch %6 yaw %7 deg")
        .arg(fixed(m_time, 2), mm(m_pose.x), mm(m_pose.y), mm(m_pose.z), deg(m_pose.roll),
             deg(m_pose.pitch), deg(m_pose.yaw));
}

void PlatformView::setOutOfDate(const QString &reason)
{
    d->outOfDate->setText(reason);
    d->outOfDate->setVisible(!reason.isEmpty());
}

QString PlatformView::outOfDateReason() const
{
    return d->outOfDate->text();
}

QImage PlatformView::grabView()
{
    return d->quick ? d->quick->grabFramebuffer() : QImage();
}

void PlatformView::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange) {
        d->retranslate();
        d->caption->setText(captionLines(caption()));
    }
    QWidget::changeEvent(event);
}

} // namespace bs::widgets
