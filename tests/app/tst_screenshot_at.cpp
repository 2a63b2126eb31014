// --screenshot OUT.png --at SECONDS under a display (Xvfb, run from CTest through xvfb-run):
// the same time gives the same picture, another time another one (issue 11); --at after the end
// of the motion writes nothing and exits 1.
#include "app_run.h"

#include <QFileInfo>
#include <QImage>
#include <QTemporaryDir>
#include <QTest>

using namespace app_test;

namespace {

//! More than the status bar's height at the bottom of the window [px].
constexpr int kStatusBarPx = 40;

//! The program under this test's display (the one xvfb-run gave, QT_QPA_PLATFORM=xcb from CTest).
Run screenshot(const QStringList &arguments)
{
    return runApp(arguments, /*noDisplay=*/false);
}

} // namespace

class TestScreenshotAt : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        if (qEnvironmentVariableIsEmpty("DISPLAY"))
            QSKIP("needs a display: CTest runs this test under xvfb-run");
    }

    void sameTimeSamePictureOtherTimeOther()
    {
        QTemporaryDir dir;
        const QString project = example("surf-sync.json");
        const QString a = dir.filePath(QStringLiteral("a.png"));
        const QString b = dir.filePath(QStringLiteral("b.png"));
        const QString c = dir.filePath(QStringLiteral("c.png"));
        for (const auto &[file, at] :
             {std::pair{a, "1.5"}, std::pair{b, "1.5"}, std::pair{c, "5"}}) {
            const Run run = screenshot({QStringLiteral("--screenshot"), file,
                                        QStringLiteral("--at"), QString::fromLatin1(at), project});
            QVERIFY2(run.exitCode == 0, qPrintable(run.describe()));
        }
        // Without the status bar at the bottom, which says how long planning took.
        auto picture = [](const QString &file) {
            const QImage whole(file);
            return whole.copy(0, 0, whole.width(), whole.height() - kStatusBarPx);
        };
        const QImage ia = picture(a), ib = picture(b), ic = picture(c);
        QVERIFY(!ia.isNull() && !ic.isNull());
        QCOMPARE(QImage(a).size(), QSize(1600, 1000)); // --screenshot's size: the window fits it
        QCOMPARE(ia.size(), ic.size());
        QVERIFY2(ia == ib, "two screenshots at the same time differ");
        QVERIFY2(ia != ic, "screenshots at 1.5 s and 5 s are the same picture");
    }

    void atAfterTheEndWritesNothing()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("late.png"));
        const Run run = screenshot({QStringLiteral("--screenshot"), out, QStringLiteral("--at"),
                                    QStringLiteral("999"), example("surf-sync.json")});
        QCOMPARE(run.exitCode, 1); // bad input: the time and the project disagree, as T < T_min
        QVERIFY(!QFileInfo::exists(out));
        const QString err = QString::fromUtf8(run.err);
        QVERIFY2(err.contains(QStringLiteral("--at 999")) &&
                     err.contains(QStringLiteral("the motion ends at")),
                 qPrintable(run.describe()));
    }
};

QTEST_GUILESS_MAIN(TestScreenshotAt)
#include "tst_screenshot_at.moc"
