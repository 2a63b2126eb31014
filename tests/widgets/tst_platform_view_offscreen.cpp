// The 3D view where OpenGL cannot be drawn (Qt's offscreen platform, as every other widget
// test): a one-line placeholder, and the pose, the limit use and the caption still right.
#include "platform_view_fixture.h"
#include "widgets/platform_view.h"

#include <QLocale>
#include <QSignalSpy>
#include <QTest>

#include <cmath>

using bs::planner::Pose;
using bs::widgets::PlatformView;

class TestPlatformViewOffscreen : public QObject
{
    Q_OBJECT

private slots:
    void showsThePlaceholder()
    {
        QCOMPARE(QGuiApplication::platformName(), QStringLiteral("offscreen"));
        QVERIFY(!PlatformView::canRender3D());
        PlatformView view;
        view.show();
        QVERIFY(!view.isRendering());
        QVERIFY(view.placeholderText().contains(QStringLiteral("OpenGL")));
        QVERIFY(!view.placeholderText().contains(QLatin1Char('\n')));
        QVERIFY(view.grabView().isNull());
    }

    void atHomeWithoutAMotion()
    {
        PlatformView view;
        view.setPlatform(paper::geometry(), bs::planner::Limits{});
        view.setTime(3.0);
        const Pose p = view.pose();
        QCOMPARE(p.x, 0.0);
        QCOMPARE(p.z, 0.0);
        QCOMPARE(p.yaw, 0.0);
        // Home: every cylinder 657 mm (paper Table 3, row 1) against the stroke 500..800 mm:
        // |657 - 650| / 150 = 0.047, at rest.
        const auto home = bs::planner::legLengths(paper::geometry(), Pose{});
        for (int i = 0; i < 6; ++i) {
            QVERIFY(std::abs(view.limitUse()[i] - std::abs(home[i] - 650.0) / 150.0) < 1e-12);
            QVERIFY(std::abs(view.limitUse()[i] - 0.047) < 0.005);
        }
    }

    void poseAndLimitUseFollowTheTime()
    {
        PlatformView view;
        bs::planner::Limits limits; // stroke 500..800 mm, 100 mm/s, 400 mm/s^2
        view.setPlatform(paper::geometry(), limits);
        const Pose to{40.0,
                      -25.0,
                      30.0,
                      view_fixture::deg(3.0),
                      view_fixture::deg(-2.0),
                      view_fixture::deg(5.0)};
        const auto spline = view_fixture::move(to, 4.0);
        QVERIFY(spline);
        view.setMotion(spline, nullptr);

        // Arrived: the pose is the via point, the cylinders at rest at its lengths.
        view.setTime(4.0);
        QVERIFY(std::abs(view.pose().x - 40.0) < 1e-6);
        QVERIFY(std::abs(view.pose().y + 25.0) < 1e-6);
        QVERIFY(std::abs(view.pose().z - 30.0) < 1e-6);
        QVERIFY(std::abs(view.pose().roll - view_fixture::deg(3.0)) < 1e-9);
        QVERIFY(std::abs(view.pose().pitch - view_fixture::deg(-2.0)) < 1e-9);
        QVERIFY(std::abs(view.pose().yaw - view_fixture::deg(5.0)) < 1e-9);
        const auto end = bs::planner::legLengths(paper::geometry(), to);
        for (int i = 0; i < 6; ++i)
            QVERIFY(std::abs(view.limitUse()[i] - std::abs(end[i] - 650.0) / 150.0) < 1e-6);

        // Half way, moving: the largest of the three ratios, computed here from the spline.
        view.setTime(2.0);
        const auto s = spline->evaluate(2.0);
        for (int i = 0; i < 6; ++i) {
            const double expected =
                std::max({std::abs(s.position[i] - 650.0) / 150.0, std::abs(s.velocity[i]) / 100.0,
                          std::abs(s.acceleration[i]) / 400.0});
            QVERIFY(std::abs(view.limitUse()[i] - expected) < 1e-12);
        }
        // The pose half way has the lengths of the spline there.
        const auto lengths = bs::planner::legLengths(paper::geometry(), view.pose());
        for (int i = 0; i < 6; ++i)
            QVERIFY(std::abs(lengths[i] - s.position[i]) < 1e-6);

        // With the pose track (what the window gives): the same poses.
        const auto track = bs::planner::trackPoses(paper::geometry(), *spline, Pose{}, 0.1);
        QVERIFY(track);
        view.setMotion(spline, std::make_shared<const bs::planner::PoseTrack>(*track));
        view.setTime(4.0);
        QVERIFY(std::abs(view.pose().x - 40.0) < 1e-6);
        QVERIFY(std::abs(view.pose().yaw - view_fixture::deg(5.0)) < 1e-9);
        view.setTime(2.0);
        const auto tracked = bs::planner::legLengths(paper::geometry(), view.pose());
        for (int i = 0; i < 6; ++i)
            QVERIFY(std::abs(tracked[i] - s.position[i]) < 1e-6);

        // No motion: home again.
        view.setMotion(nullptr, nullptr);
        QCOMPARE(view.pose().x, 0.0);
    }

    void colourThresholds()
    {
        QCOMPARE(PlatformView::colourForUse(0.0), PlatformView::colourForUse(0.79));
        QVERIFY(PlatformView::colourForUse(0.79) != PlatformView::colourForUse(0.8));
        QCOMPARE(PlatformView::colourForUse(0.8), PlatformView::colourForUse(0.97));
        QVERIFY(PlatformView::colourForUse(0.97) != PlatformView::colourForUse(0.98));
        QCOMPARE(PlatformView::colourForUse(0.98), PlatformView::colourForUse(1.5));
    }

    void captionReadsTheTimeAndThePose()
    {
        PlatformView view;
        view.setPlatform(paper::geometry(), bs::planner::Limits{});
        view.setMotion(view_fixture::move(Pose{10.0, -3.2, 5.0, view_fixture::deg(1.2), 0, 0}, 4.0),
                       nullptr);
        view.setTime(4.0);
        const QLocale locale;
        QCOMPARE(view.caption(),
                 QStringLiteral("t = %1 s  x %2 y %3 z %4 mm  roll %5 pitch %6 yaw %7 deg")
                     .arg(locale.toString(4.0, 'f', 2), locale.toString(10.0, 'f', 1),
                          locale.toString(-3.2, 'f', 1), locale.toString(5.0, 'f', 1),
                          locale.toString(1.2, 'f', 2), locale.toString(0.0, 'f', 2),
                          locale.toString(0.0, 'f', 2)));
    }

    void aSceneIsReadWithoutDrawing()
    {
        PlatformView view;
        QSignalSpy loaded(&view, &PlatformView::sceneLoaded);
        const QString bad = QStringLiteral(BS_SOURCE_DIR "/README.md");
        view.setScene(bad, QStringLiteral("surfboard"));
        QVERIFY(loaded.wait(10000));
        QCOMPARE(loaded.first().at(0).toBool(), false);
        QVERIFY(loaded.first().at(1).toString().startsWith(bad));
        view.setTime(1.0);
        QCOMPARE(view.pose().x, 0.0);
    }
};

QTEST_MAIN(TestPlatformViewOffscreen)
#include "tst_platform_view_offscreen.moc"
