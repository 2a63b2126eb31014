// The glTF export (issue 8, items 5 and 6): the file name's extension chooses binary (.glb) or
// text (.gltf) glTF, both one self-contained file that --verify reads; the platform's animation
// is found by its name beside the scene's own; an exported file used as the scene is re-exported
// with its platform animation replaced; a scene animation that moves the platform node, another
// extension, a cancel: refused, nothing written.
#include "model/gltf_export.h"
#include "model/motion_verify.h"
#include "plan_example.h"
#include "test_files.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include <atomic>
#include <cmath>

using namespace bs;
using namespace bs::test;
using namespace Qt::StringLiterals;

namespace {

QStringList entries(const QTemporaryDir &dir)
{
    return QDir(dir.path()).entryList(QDir::NoDotAndDotDot | QDir::AllEntries, QDir::Name);
}

//! The names of the scene's animations and the node each one's first channel moves.
QStringList animations(const QString &path)
{
    Assimp::Importer importer;
    const aiScene *scene = importer.ReadFile(QFile::encodeName(path).toStdString(), 0);
    if (!scene)
        qFatal("Assimp cannot read %s: %s", qPrintable(path), importer.GetErrorString());
    QStringList names;
    for (unsigned i = 0; i < scene->mNumAnimations; ++i) {
        const aiAnimation *a = scene->mAnimations[i];
        names << QStringLiteral("%1 on %2")
                     .arg(QString::fromUtf8(a->mName.C_Str()),
                          a->mNumChannels ? QString::fromUtf8(a->mChannels[0]->mNodeName.C_Str())
                                          : QString());
    }
    return names;
}

} // namespace

class TestGltf : public QObject
{
    Q_OBJECT
private slots:
    void extensionChoosesTheFormat_data();
    void extensionChoosesTheFormat();
    void otherExtensionsAreRefused();
    void verifyFindsThePlatformAnimationByName();
    void verifyWantsThePlatformAnimation();
    void exportedFileAsScene_data();
    void exportedFileAsScene();
    void sceneAnimationOnThePlatformNodeIsRefused();
    void cancelWritesNothing();
};

void TestGltf::extensionChoosesTheFormat_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("name");
    QTest::addColumn<bool>("binary");
    for (const char *file : {"surf-waves.json", "earthquake-room.json"}) {
        QTest::addRow("%s, .glb", file) << QString::fromLatin1(file) << u"m.glb"_s << true;
        QTest::addRow("%s, .gltf", file) << QString::fromLatin1(file) << u"m.gltf"_s << false;
    }
    QTest::newRow("upper case .GLTF") << u"surf-waves.json"_s << u"M.GLTF"_s << false;
}

void TestGltf::extensionChoosesTheFormat()
{
    QFETCH(QString, file);
    QFETCH(QString, name);
    QFETCH(bool, binary);
    QTemporaryDir dir;
    const QString path = dir.filePath(name);
    const Exported e = planExample(file);
    QString error;
    QVERIFY2(exportGltf(*e.motion, path, &error), qPrintable(error));
    // One file: no .bin beside a .gltf, no temporary left over.
    QCOMPARE(entries(dir), QStringList{name});

    const QByteArray bytes = readAll(path);
    QCOMPARE(bytes.startsWith("glTF"), binary);
    if (!binary) {
        QJsonParseError parse;
        const QJsonObject root = QJsonDocument::fromJson(bytes, &parse).object();
        QCOMPARE(parse.error, QJsonParseError::NoError);
        QCOMPARE(root[u"asset"_s][u"version"_s].toString(), u"2.0"_s);
        const QJsonArray buffers = root[u"buffers"_s].toArray();
        QVERIFY(!buffers.isEmpty());
        for (const QJsonValue &buffer : buffers)
            QVERIFY2(
                buffer[u"uri"_s].toString().startsWith(u"data:application/octet-stream;base64,"_s),
                qPrintable(buffer[u"uri"_s].toString().left(60)));
    }

    const MotionCheck check = verifyMotionFile(path);
    QVERIFY2(check.ok, qPrintable(check.message));
    QCOMPARE(check.kind, u"gltf"_s);
    QCOMPARE(check.samples, qint64(e.motion->samples().size()));
    QVERIFY(std::abs(check.totalTime - e.result.totalTime) < 1e-5);
    QVERIFY(std::abs(check.rateHz - 100.0) < 1e-3);
}

void TestGltf::otherExtensionsAreRefused()
{
    QTemporaryDir dir;
    const Exported e = planExample(u"surf-waves.json"_s);
    for (const QString &name : {u"m.obj"_s, u"m"_s, u"m.glb.tmp"_s}) {
        QString error;
        QVERIFY(!exportGltf(*e.motion, dir.filePath(name), &error));
        QVERIFY2(error.contains(u"must end in .glb (binary) or .gltf (text)"_s), qPrintable(error));
        QVERIFY2(error.startsWith(dir.filePath(name)), qPrintable(error));
    }
    QCOMPARE(entries(dir), QStringList());
}

void TestGltf::verifyFindsThePlatformAnimationByName()
{
    // surf.gltf has an animation of its own (the wave crest rolls in) that comes first; the
    // platform's must be the one --verify reads: 1201 keys over 12 s, not the crest's 3.
    QTemporaryDir dir;
    const Exported e = planExample(u"surf-waves.json"_s);
    QCOMPARE(animations(QStringLiteral(BS_SOURCE_DIR "/assets/scenes/surf.gltf")),
             QStringList{u"wave_crest_rolls_in on wave_crest"_s});
    for (const QString &name : {u"m.glb"_s, u"m.gltf"_s}) {
        const QString path = dir.filePath(name);
        QString error;
        QVERIFY2(exportGltf(*e.motion, path, &error), qPrintable(error));
        QCOMPARE(animations(path), (QStringList{u"wave_crest_rolls_in on wave_crest"_s,
                                                u"balance-studio-motion on surfboard"_s}));
        const MotionCheck check = verifyMotionFile(path);
        QVERIFY2(check.ok, qPrintable(check.message));
        QCOMPARE(check.samples, qint64(1201));
        QVERIFY(std::abs(check.totalTime - 12.0) < 1e-5);
    }
}

void TestGltf::verifyWantsThePlatformAnimation()
{
    // The bundled scene has an animation, but not the platform's.
    const QString scene = QStringLiteral(BS_SOURCE_DIR "/assets/scenes/surf.gltf");
    const MotionCheck check = verifyMotionFile(scene);
    QVERIFY(!check.ok);
    QCOMPARE(check.kind, u"gltf"_s);
    QVERIFY2(check.message.contains(
                 u"the glTF has no animation named \"balance-studio-motion\" (it has 1 other"_s),
             qPrintable(check.message));
}

void TestGltf::exportedFileAsScene_data()
{
    QTest::addColumn<QString>("first");
    QTest::addColumn<QString>("second");
    QTest::newRow(".glb as the scene of a .glb") << u"a.glb"_s << u"b.glb"_s;
    QTest::newRow(".glb as the scene of a .gltf") << u"a.glb"_s << u"b.gltf"_s;
    QTest::newRow(".gltf as the scene of a .glb") << u"a.gltf"_s << u"b.glb"_s;
}

void TestGltf::exportedFileAsScene()
{
    QFETCH(QString, first);
    QFETCH(QString, second);
    QTemporaryDir dir;
    const Exported e = planExample(u"surf-waves.json"_s);
    QString error;
    QVERIFY2(exportGltf(*e.motion, dir.filePath(first), &error), qPrintable(error));

    // The export used as the scene (as --scene does): its platform animation is replaced, not
    // doubled, and the scene's own animation stays.
    Motion again = *e.motion;
    again.scene->path = dir.filePath(first);
    QVERIFY2(exportGltf(again, dir.filePath(second), &error), qPrintable(error));
    QCOMPARE(animations(dir.filePath(second)),
             (QStringList{u"wave_crest_rolls_in on wave_crest"_s,
                          u"balance-studio-motion on surfboard"_s}));
    const MotionCheck check = verifyMotionFile(dir.filePath(second));
    QVERIFY2(check.ok, qPrintable(check.message));
    QCOMPARE(check.samples, qint64(e.motion->samples().size()));
}

void TestGltf::sceneAnimationOnThePlatformNodeIsRefused()
{
    // Linked to the wave crest, which the scene's own animation moves: the two would fight.
    QTemporaryDir dir;
    const Exported e = planExample(u"surf-waves.json"_s);
    Motion motion = *e.motion;
    motion.scene->platformNode = u"wave_crest"_s;
    QString error;
    QVERIFY(!exportGltf(motion, dir.filePath(u"m.gltf"_s), &error));
    QVERIFY2(error.contains(u"the scene's animation \"wave_crest_rolls_in\" already moves the "
                            u"platform node \"wave_crest\""_s),
             qPrintable(error));
    QCOMPARE(entries(dir), QStringList());
}

void TestGltf::cancelWritesNothing()
{
    QTemporaryDir dir;
    const Exported e = planExample(u"surf-waves.json"_s);
    const std::atomic<bool> cancel{true};
    for (const QString &name : {u"m.glb"_s, u"m.gltf"_s}) {
        QString error;
        QVERIFY(!exportGltf(*e.motion, dir.filePath(name), &error, &cancel));
        QCOMPARE(error, dir.filePath(name) + u": cancelled"_s);
    }
    QCOMPARE(entries(dir), QStringList());
}

QTEST_GUILESS_MAIN(TestGltf)
#include "tst_gltf.moc"
