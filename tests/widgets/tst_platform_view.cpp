// The 3D view drawn (issue 11): under Xvfb (Mesa's software OpenGL), from CTest through xvfb-run.
// The pixels a user sees: a cylinder at its stroke limit in the warning colour, the top plate
// moving with the cursor, the same time giving the same frame, the scene's mesh on the plate.
#include "platform_view_fixture.h"
#include "widgets/platform_view.h"

#include <QApplication>
#include <QColor>
#include <QImage>
#include <QQuickWidget>
#include <QSignalSpy>
#include <QTest>
#include <QVBoxLayout>
#include <QWheelEvent>

#include <cmath>

using bs::planner::Pose;
using bs::widgets::PlatformView;

namespace {

//! Pixels of about `colour`'s hue (within `hueTolerance` degrees), well saturated and not dark:
//! a lit, shaded surface of that colour.
int pixelsOfHue(const QImage &image, const QColor &colour, int hueTolerance = 6,
                int minSaturation = 150)
{
    const int hue = colour.hsvHue();
    int count = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = QColor::fromRgb(image.pixel(x, y));
            if (c.hsvSaturation() < minSaturation || c.value() < 60)
                continue;
            const int d = std::abs(c.hsvHue() - hue);
            if (std::min(d, 360 - d) <= hueTolerance)
                ++count;
        }
    }
    return count;
}

//! The centroid of the dark pixels (the treadmill deck and its shadow).
QPointF darkCentroid(const QImage &image, int *count = nullptr)
{
    double sx = 0, sy = 0;
    int n = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = QColor::fromRgb(image.pixel(x, y));
            if (c.value() < 70 && c.hsvSaturation() < 80) {
                sx += x;
                sy += y;
                ++n;
            }
        }
    }
    if (count)
        *count = n;
    return n ? QPointF(sx / n, sy / n) : QPointF();
}

//! The highest image row with at least 20 dark pixels: the top edge of the deck seen from the
//! front (its shadow on the floor lies below).
int darkTop(const QImage &image)
{
    for (int y = 0; y < image.height(); ++y) {
        int n = 0;
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = QColor::fromRgb(image.pixel(x, y));
            n += c.value() < 70 && c.hsvSaturation() < 80;
        }
        if (n >= 20)
            return y;
    }
    return -1;
}

} // namespace

class TestPlatformView : public QObject
{
    Q_OBJECT

private:
    std::unique_ptr<QWidget> m_window;
    PlatformView *m_view = nullptr;

    QImage frame() { return m_view->grabView().convertToFormat(QImage::Format_RGB32); }

private slots:
    void init()
    {
        m_window = std::make_unique<QWidget>();
        auto *layout = new QVBoxLayout(m_window.get());
        m_view = new PlatformView(m_window.get());
        layout->addWidget(m_view);
        m_window->resize(640, 520);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        m_view->setPlatform(paper::geometry(), bs::planner::Limits{});
    }
    void cleanup() { m_window.reset(); }

    void rendersUnderAWindowSystem()
    {
        QVERIFY2(PlatformView::canRender3D(),
                 "no OpenGL 3 under this display: run under xvfb-run with Mesa (libgl1-mesa-dri)");
        QVERIFY(m_view->isRendering());
        QVERIFY(m_view->placeholderText().isEmpty());
        const QImage image = frame();
        QVERIFY(!image.isNull());
        QVERIFY(image.width() > 100 && image.height() > 100);
    }

    void aGrabOfTheWindowHoldsThe3DPicture()
    {
        // What --screenshot does: QWidget::grab() of the whole window, not of the view alone.
        const QImage window = m_window->grab().toImage().convertToFormat(QImage::Format_RGB32);
        const int calm = pixelsOfHue(window, PlatformView::colourForUse(0.0));
        QVERIFY2(calm > 500, qPrintable(QStringLiteral("calm-coloured pixels: %1").arg(calm)));
        // A grab right after a change, with no event processed between, shows the change.
        bs::planner::Limits atLimit;
        atLimit.strokeMin = 657.0 - 300.0;
        atLimit.strokeMax = 657.0;
        m_view->setPlatform(paper::geometry(), atLimit);
        const QImage warned = m_window->grab().toImage().convertToFormat(QImage::Format_RGB32);
        QVERIFY(pixelsOfHue(warned, PlatformView::colourForUse(1.0)) > 500);
        QCOMPARE(pixelsOfHue(warned, PlatformView::colourForUse(0.0)), 0);
    }

    void cylinderAtItsStrokeLimitIsDrawnInTheWarningColour()
    {
        const QColor warning = PlatformView::colourForUse(1.0);
        const QColor ok = PlatformView::colourForUse(0.0);
        // At rest, home: every cylinder 657 mm. Mid-stroke limits: nothing warns.
        bs::planner::Limits mid;
        mid.strokeMin = 657.0 - 150.0;
        mid.strokeMax = 657.0 + 150.0;
        m_view->setPlatform(paper::geometry(), mid);
        const QImage calm = frame();
        QCOMPARE(pixelsOfHue(calm, warning), 0);
        QVERIFY2(pixelsOfHue(calm, ok) > 500, "the six cylinders are drawn in the calm colour");

        // A pose that lengthens some cylinders; the stroke ends at the longest one.
        const Pose leaning{60.0, 0.0, 0.0, 0.0, view_fixture::deg(4.0), 0.0};
        const auto lengths = bs::planner::legLengths(paper::geometry(), leaning);
        const double longest = *std::max_element(lengths.begin(), lengths.end());
        m_view->setMotion(view_fixture::move(leaning, 4.0), nullptr);
        m_view->setTime(4.0); // arrived, at rest
        bs::planner::Limits atLimit;
        atLimit.strokeMin = longest - 300.0;
        atLimit.strokeMax = longest;
        m_view->setPlatform(paper::geometry(), atLimit);
        int atLimitCount = 0;
        for (int i = 0; i < 6; ++i)
            atLimitCount += m_view->limitUse()[i] >= PlatformView::kWarningUse;
        QVERIFY(atLimitCount >= 1 && atLimitCount < 6);
        const QImage warned = frame();
        QVERIFY2(
            pixelsOfHue(warned, warning) > 300,
            qPrintable(
                QStringLiteral("warning-coloured pixels: %1").arg(pixelsOfHue(warned, warning))));
    }

    void movingTheTimeMovesTheTopPlate()
    {
        // +x: seen from above (x to the right of the screen) the deck moves right.
        m_view->setMotion(view_fixture::move(Pose{80.0, 0, 0, 0, 0, 0}, 4.0), nullptr);
        m_view->setView(PlatformView::View::Top);
        m_view->setTime(0.0);
        const QImage before = frame();
        m_view->setTime(4.0);
        const QImage after = frame();
        QVERIFY(before != after);
        int n0 = 0, n1 = 0;
        const QPointF c0 = darkCentroid(before, &n0), c1 = darkCentroid(after, &n1);
        QVERIFY(n0 > 1000 && n1 > 1000);
        QVERIFY2(c1.x() - c0.x() > 5.0,
                 qPrintable(QStringLiteral("deck x %1 -> %2").arg(c0.x()).arg(c1.x())));
        QVERIFY(std::abs(c1.y() - c0.y()) < 3.0);

        // +z: seen from the front the deck rises (up the screen is -y in the image).
        m_view->setMotion(view_fixture::move(Pose{0, 0, 80.0, 0, 0, 0}, 4.0), nullptr);
        m_view->setView(PlatformView::View::Front);
        m_view->setTime(0.0);
        const int low = darkTop(frame());
        m_view->setTime(4.0);
        const int high = darkTop(frame());
        QVERIFY(low > 0 && high > 0);
        QVERIFY2(low - high > 5,
                 qPrintable(QStringLiteral("deck top %1 -> %2").arg(low).arg(high)));
    }

    void dragOrbitsWheelZoomsDoubleClickResets()
    {
        auto *quick = m_view->findChild<QQuickWidget *>();
        QVERIFY(quick);
        const QImage home = frame();
        const QPoint centre = quick->rect().center();
        QTest::mousePress(quick, Qt::LeftButton, {}, centre);
        QMouseEvent move(QEvent::MouseMove, QPointF(centre + QPoint(120, 0)),
                         quick->mapToGlobal(QPointF(centre + QPoint(120, 0))), Qt::NoButton,
                         Qt::LeftButton, {});
        QApplication::sendEvent(quick, &move);
        QTest::mouseRelease(quick, Qt::LeftButton, {}, centre + QPoint(120, 0));
        const QImage turned = frame();
        QVERIFY(turned != home);

        // Zooming in: the cylinders take more of the frame.
        const int before = pixelsOfHue(turned, PlatformView::colourForUse(0.0));
        QWheelEvent wheel(QPointF(centre), quick->mapToGlobal(QPointF(centre)), QPoint(),
                          QPoint(0, 360), Qt::NoButton, {}, Qt::NoScrollPhase, false);
        QApplication::sendEvent(quick, &wheel);
        const int after = pixelsOfHue(frame(), PlatformView::colourForUse(0.0));
        QVERIFY2(after > before * 1.2,
                 qPrintable(QStringLiteral("%1 -> %2").arg(before).arg(after)));

        QTest::mouseDClick(quick, Qt::LeftButton, {}, centre);
        QCOMPARE(frame(), home);
    }

    void theSameTimeGivesTheSameFrame()
    {
        m_view->setMotion(view_fixture::move(Pose{30, -20, 40, view_fixture::deg(3), 0, 0}, 5.0),
                          nullptr);
        m_view->setTime(2.2);
        const QImage first = frame();
        m_view->setTime(4.1);
        QVERIFY(frame() != first);
        m_view->setTime(2.2);
        QCOMPARE(frame(), first);
    }

    void theScenesPlatformMeshRidesOnThePlate()
    {
        m_view->setView(PlatformView::View::Top);
        const QImage without = frame();
        QSignalSpy loaded(m_view, &PlatformView::sceneLoaded);
        m_view->setScene(QStringLiteral(BS_SOURCE_DIR "/assets/scenes/surf.gltf"),
                         QStringLiteral("surfboard"));
        QVERIFY(m_view->isLoadingScene());
        QVERIFY(loaded.wait(10000));
        QCOMPARE(loaded.first().at(0).toBool(), true);
        QVERIFY(!m_view->isLoadingScene());
        const QImage with = frame();
        // The board's material, linear (0.95, 0.75, 0.2) as glTF says: a light yellow on screen
        // (sRGB about (250, 225, 124)), drawn partly see-through, unlike anything else here.
        const QColor board = QColor::fromRgbF(0.95f, 0.75f, 0.2f);
        const int before = pixelsOfHue(without, board, 8, 40);
        const int after = pixelsOfHue(with, board, 8, 40);
        QVERIFY2(
            after > before + 5000,
            qPrintable(QStringLiteral("board pixels %1 with, %2 without").arg(after).arg(before)));
    }

    void aBadSceneIsNamedAndTheViewGoesOn()
    {
        QSignalSpy loaded(m_view, &PlatformView::sceneLoaded);
        const QString missing = QStringLiteral(BS_BINARY_DIR "/no-such-scene.gltf");
        m_view->setScene(missing, QStringLiteral("surfboard"));
        QVERIFY(loaded.wait(10000));
        QCOMPARE(loaded.first().at(0).toBool(), false);
        QVERIFY2(loaded.first().at(1).toString().contains(missing),
                 qPrintable(loaded.first().at(1).toString()));

        loaded.clear();
        m_view->setScene(QStringLiteral(BS_SOURCE_DIR "/assets/scenes/surf.gltf"),
                         QStringLiteral("no_such_node"));
        QVERIFY(loaded.wait(10000));
        QCOMPARE(loaded.first().at(0).toBool(), false);
        QVERIFY(loaded.first().at(1).toString().contains(QStringLiteral("no_such_node")));
        QVERIFY(!frame().isNull());
    }
};

QTEST_MAIN(TestPlatformView)
#include "tst_platform_view.moc"
