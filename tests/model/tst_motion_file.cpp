// Motion files: export -> independent verification for every bundled example in every format;
// one flipped sample, a removed line, a changed scene, a lowered limit each fail with the right
// message; infeasible or unverified plans are never written; the glTF re-imports with Assimp.
#include "model/gltf_export.h"
#include "model/motion_file.h"
#include "model/motion_verify.h"
#include "model/project.h"
#include "model/scene_link.h"
#include "plan_example.h"
#include "planner/plan.h"
#include "test_files.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include <cmath>
#include <numbers>

using namespace bs;
using namespace bs::test;

namespace {

//! A JSON motion file whose samples.sha256 is recomputed after an edit: a writer that lies.
QByteArray withRecomputedChecksum(QByteArray json)
{
    const qsizetype begin = json.indexOf("\"data\": [");
    QByteArray canonical;
    const QList<QByteArray> lines = json.mid(begin).split('\n');
    for (qsizetype i = 1; i < lines.size(); ++i) {
        QByteArray line = lines[i].trimmed();
        if (!line.startsWith('['))
            break;
        if (line.endsWith(','))
            line.chop(1);
        canonical += line.mid(1, line.size() - 2) + '\n';
    }
    const QByteArray hash = QCryptographicHash::hash(canonical, QCryptographicHash::Sha256).toHex();
    static const QRegularExpression declared(
        QStringLiteral("\"sha256\": \"[0-9a-f]{64}\",\n(\\s+)\"data\""));
    QString text = QString::fromUtf8(json);
    text.replace(declared,
                 QStringLiteral("\"sha256\": \"%1\",\n\\1\"data\"").arg(QString::fromLatin1(hash)));
    return text.toUtf8();
}

} // namespace

class TestMotionFile : public QObject
{
    Q_OBJECT
private slots:
    void sampleTimesFollowTheRule();
    void canonicalNumbers();
    void exportThenVerify_data();
    void exportThenVerify();
    void ratesAtTheEdges_data();
    void ratesAtTheEdges();
    void tamperedFilesFail();
    void dishonestWriterIsCaught();
    void sceneChangesFail();
    void csvDamageFails();
    void refusesBadPlans();
    void failedWriteLeavesNothing();
    void gltfReimports();
};

void TestMotionFile::sampleTimesFollowTheRule()
{
    // K = max(1, ceil(T rate - 1/2)) grid samples, then T: the last step is 0.5-1.5 periods.
    auto times = sampleTimes(8.0, 100.0);
    QCOMPARE(times.size(), std::size_t(801));
    QCOMPARE(times.front(), 0.0);
    QCOMPARE(times.back(), 8.0);
    QVERIFY(std::abs(times[799] - 7.99) < 1e-12);
    times = sampleTimes(8.003, 100.0);
    QCOMPARE(times.size(), std::size_t(801));
    QVERIFY(std::abs(times.back() - times[799] - 0.013) < 1e-12);
    times = sampleTimes(8.006, 100.0);
    QCOMPARE(times.size(), std::size_t(802));
    QVERIFY(std::abs(times.back() - times[800] - 0.006) < 1e-12);
}

void TestMotionFile::canonicalNumbers()
{
    QCOMPARE(sampleNumber(-1e-9), QByteArray("0.000000"));
    QCOMPARE(sampleNumber(-0.0), QByteArray("0.000000"));
    QCOMPARE(sampleNumber(-0.0000006), QByteArray("-0.000001"));
    QCOMPARE(sampleNumber(656.7070954), QByteArray("656.707095"));
    QCOMPARE(canonicalSampleLine({0.01, 700.5, -3.25}),
             QByteArray("0.010000,700.500000,-3.250000\n"));
}

void TestMotionFile::exportThenVerify_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("format");
    for (const char *file :
         {"paper-table2.json", "paper-table3.json", "surf-waves.json", "earthquake-room.json"}) {
        const bool scene = QByteArray(file).contains("surf") || QByteArray(file).contains("quake");
        for (const char *format : {"motion", "csv", "gltf"}) {
            if (QByteArray(format) == "gltf" && !scene)
                continue;
            QTest::addRow("%s, %s", file, format)
                << QString::fromLatin1(file) << QString::fromLatin1(format);
        }
    }
}

void TestMotionFile::exportThenVerify()
{
    QFETCH(QString, file);
    QFETCH(QString, format);
    QTemporaryDir dir;
    const Exported e = planExample(file);
    QString error;
    QString path;
    if (format == QLatin1String("motion")) {
        path = dir.filePath(QStringLiteral("m.json"));
        QVERIFY2(writeFileAtomically(path, serializeMotion(*e.motion, path), &error),
                 qPrintable(error));
    } else if (format == QLatin1String("csv")) {
        path = dir.filePath(QStringLiteral("m.csv"));
        QVERIFY2(writeFileAtomically(path, serializeMotionCsv(*e.motion, path), &error),
                 qPrintable(error));
    } else {
        path = dir.filePath(QStringLiteral("m.glb"));
        QVERIFY2(exportGltf(*e.motion, path, &error), qPrintable(error));
    }
    const MotionCheck check = verifyMotionFile(path);
    QVERIFY2(check.ok, qPrintable(check.message));
    QCOMPARE(check.kind, format == QLatin1String("motion") ? QStringLiteral("motion") : format);
    QCOMPARE(check.samples, qint64(e.motion->samples().size()));
    QVERIFY(std::abs(check.totalTime - e.result.totalTime) < 1e-5);
    QVERIFY(std::abs(check.rateHz - 100.0) < 1e-3);
    if (format != QLatin1String("gltf")) {
        // The stated tolerances at 100 Hz: 2 d / h and 4 d / h^2 with d = 0.5e-6 mm.
        QVERIFY(std::abs(check.velocityTolerance - 1e-4) < 1e-9);
        QVERIFY(std::abs(check.accelerationTolerance - 0.02) < 1e-6);
        QCOMPARE(check.scenePath.isEmpty(), !e.motion->scene);
    }
}

void TestMotionFile::ratesAtTheEdges_data()
{
    QTest::addColumn<double>("rate");
    QTest::newRow("10 Hz") << 10.0;
    QTest::newRow("33.3 Hz") << 33.3;
    QTest::newRow("1000 Hz") << 1000.0;
}

void TestMotionFile::ratesAtTheEdges()
{
    QFETCH(double, rate);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("m.json"));
    const Exported e = planExample(QStringLiteral("earthquake-room.json"), rate);
    QString error;
    QVERIFY2(writeFileAtomically(path, serializeMotion(*e.motion, path), &error),
             qPrintable(error));
    const MotionCheck check = verifyMotionFile(path);
    QVERIFY2(check.ok, qPrintable(check.message));
    QCOMPARE(check.rateHz, rate);
}

void TestMotionFile::tamperedFilesFail()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("m.json"));
    const Exported e = planExample(QStringLiteral("paper-table3.json"));
    QString error;
    QVERIFY(writeFileAtomically(path, serializeMotion(*e.motion, path), &error));
    const QByteArray good = readAll(path);
    const QString bad = dir.filePath(QStringLiteral("bad.json"));
    auto verifyBad = [&](const QByteArray &data) {
        writeAll(bad, data);
        return verifyMotionFile(bad);
    };

    // One sample flipped: the checksum says so.
    QByteArray flipped = good;
    const qsizetype at = flipped.indexOf("[4.000000,") + 12;
    flipped[at] = flipped[at] == '1' ? '2' : '1';
    MotionCheck check = verifyBad(flipped);
    QVERIFY(!check.ok);
    QVERIFY2(check.message.startsWith(
                 bad + QStringLiteral(": samples.sha256: the samples do not match their checksum")),
             qPrintable(check.message));
    QCOMPARE(check.violation->quantity, QStringLiteral("checksum"));

    // One line removed.
    QList<QByteArray> lines = good.split('\n');
    const qsizetype sampleLine = lines.indexOf(lines.value(lines.size() / 2));
    lines.removeAt(sampleLine);
    check = verifyBad(lines.join('\n'));
    QVERIFY(!check.ok);
    QVERIFY2(check.message.contains(
                 QStringLiteral("samples.data: 800 samples, but samples.count says 801")),
             qPrintable(check.message));

    // Truncated.
    check = verifyBad(good.left(good.size() / 2));
    QVERIFY2(check.message.contains(QStringLiteral("not valid JSON")), qPrintable(check.message));
    check = verifyBad(QByteArray());
    QVERIFY2(check.message.contains(QStringLiteral("not a Balance Studio motion file")),
             qPrintable(check.message));

    // Foreign: a project file, a newer version.
    check = verifyMotionFile(example(QStringLiteral("paper-table3.json")));
    QVERIFY2(check.message.endsWith(QStringLiteral(
                 "format: must be \"balance-studio-motion\", got \"balance-studio-project\"")),
             qPrintable(check.message));
    QByteArray newer = good;
    newer.replace("\"version\": 1,", "\"version\": 2,");
    check = verifyBad(newer);
    QVERIFY2(
        check.message.endsWith(QStringLiteral("version: this verifier reads version 1, got 2")),
        qPrintable(check.message));
}

void TestMotionFile::dishonestWriterIsCaught()
{
    // Edits with a recomputed checksum: the rules themselves must catch them.
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("m.json"));
    const Exported e = planExample(QStringLiteral("paper-table3.json"));
    QString error;
    QVERIFY(writeFileAtomically(path, serializeMotion(*e.motion, path), &error));
    const QByteArray good = readAll(path);
    QCOMPARE(withRecomputedChecksum(good), good);
    const QString bad = dir.filePath(QStringLiteral("bad.json"));
    auto verifyBad = [&](const QByteArray &data) {
        writeAll(bad, withRecomputedChecksum(data));
        return verifyMotionFile(bad);
    };

    // A length moved by 0.01 mm at t = 4 s, cylinder 2.
    QByteArray moved = good;
    const qsizetype row = moved.indexOf("[4.000000,");
    const qsizetype second = moved.indexOf(',', moved.indexOf(',', row) + 1) + 1;
    const qsizetype end = moved.indexOf(',', second);
    const double value = moved.mid(second, end - second).toDouble();
    moved.replace(second, end - second, QByteArray::number(value + 0.01, 'f', 6));
    MotionCheck check = verifyBad(moved);
    QVERIFY(!check.ok);
    QVERIFY2(check.message.contains(
                 QStringLiteral("samples, sample 401 at t = 4.000000 s, cylinder 2: length")),
             qPrintable(check.message));
    QVERIFY2(check.message.contains(QStringLiteral("differs from its piece")),
             qPrintable(check.message));
    QCOMPARE(check.violation->cylinder, 2);
    QCOMPARE(check.violation->time, 4.0);
    QVERIFY(std::abs(check.violation->value - check.violation->limit - 0.01) < 1e-6);

    // A lower velocity limit than the plan used: the pieces break it, named exactly.
    QByteArray lowered = good;
    lowered.replace("\"velocity_limit_mm_s\": [100, 100, 100, 100, 100, 100]",
                    "\"velocity_limit_mm_s\": [100, 100, 100, 100, 100, 50]");
    check = verifyBad(lowered);
    QVERIFY(!check.ok);
    QVERIFY2(check.message.contains(QStringLiteral("cylinder 6: velocity")),
             qPrintable(check.message));
    QVERIFY2(check.message.contains(QStringLiteral("exceeds the limit 50 mm/s")),
             qPrintable(check.message));
    QCOMPARE(check.violation->quantity, QStringLiteral("velocity"));
    QCOMPARE(check.violation->limit, 50.0);

    // A boundary that is not the one declared.
    QByteArray boundary = good;
    boundary.replace("\"end_velocity_mm_s\": [0, 0, 0, 0, 0, 0]",
                     "\"end_velocity_mm_s\": [0, 0, 0, 1, 0, 0]");
    check = verifyBad(boundary);
    QVERIFY2(check.message.contains(QStringLiteral("cylinder 4: end velocity")),
             qPrintable(check.message));

    // A stretched time axis: the total time no longer matches the knots.
    QByteArray stretched = good;
    stretched.replace("\"total_time_s\": 8,", "\"total_time_s\": 8.5,");
    check = verifyBad(stretched);
    QVERIFY2(check.message.contains(QStringLiteral("knots")) &&
                 check.message.contains(QStringLiteral("total_time_s")),
             qPrintable(check.message));
}

void TestMotionFile::sceneChangesFail()
{
    QTemporaryDir dir;
    QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("scenes")));
    const QString scenePath = dir.filePath(QStringLiteral("scenes/surf.gltf"));
    QVERIFY(QFile::copy(QStringLiteral(BS_SOURCE_DIR "/assets/scenes/surf.gltf"), scenePath));
    Exported e = planExample(QStringLiteral("surf-waves.json"));
    e.motion->scene->path = scenePath;
    const QString path = dir.filePath(QStringLiteral("m.json"));
    QString error;
    QVERIFY(writeFileAtomically(path, serializeMotion(*e.motion, path), &error));
    QVERIFY(readAll(path).contains("\"file\": \"scenes/surf.gltf\""));
    QVERIFY2(verifyMotionFile(path).ok, qPrintable(verifyMotionFile(path).message));
    const QByteArray good = readAll(path);

    // The platform node renamed in the motion file.
    writeAll(path, QByteArray(good).replace("\"platform_node\": \"surfboard\"",
                                            "\"platform_node\": \"raft\""));
    MotionCheck check = verifyMotionFile(path);
    QVERIFY2(check.message.endsWith(
                 QStringLiteral("scene.platform_node: the scene has no node named \"raft\"")),
             qPrintable(check.message));
    writeAll(path, good);

    // The scene edited.
    QFile scene(scenePath);
    QVERIFY(scene.open(QIODevice::Append));
    scene.write(" ");
    scene.close();
    check = verifyMotionFile(path);
    QVERIFY(!check.ok);
    QVERIFY2(check.message.contains(
                 QStringLiteral("scene.sha256: the scene file \"scenes/surf.gltf\" has changed")),
             qPrintable(check.message));
    QCOMPARE(check.violation->quantity, QStringLiteral("scene"));

    // The scene gone.
    QVERIFY(QFile::remove(scenePath));
    check = verifyMotionFile(path);
    QVERIFY2(check.message.contains(
                 QStringLiteral("scene.file: the scene file \"scenes/surf.gltf\" does not exist")),
             qPrintable(check.message));
}

void TestMotionFile::csvDamageFails()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("m.csv"));
    const Exported e = planExample(QStringLiteral("paper-table2.json"));
    QString error;
    QVERIFY(writeFileAtomically(path, serializeMotionCsv(*e.motion, path), &error));
    const QByteArray good = readAll(path);
    QVERIFY(good.contains("# rate_hz: 100\n# samples: 801\n"));
    QVERIFY(good.contains("\n0.000000,"));

    // A line removed.
    QList<QByteArray> lines = good.split('\n');
    lines.removeAt(lines.size() / 2);
    writeAll(path, lines.join('\n'));
    QVERIFY2(
        verifyMotionFile(path).message.contains(QStringLiteral("sha256: the samples do not match")),
        qPrintable(verifyMotionFile(path).message));

    // A lower acceleration limit in the header, with the samples intact: the finite differences
    // of the lengths name the first excess.
    writeAll(path, QByteArray(good).replace("# acceleration_limit_mm_s2: 400,400,400,400,400,400",
                                            "# acceleration_limit_mm_s2: 400,400,50,400,400,400"));
    const MotionCheck check = verifyMotionFile(path);
    QVERIFY(!check.ok);
    QVERIFY2(check.message.contains(QStringLiteral("cylinder 3: acceleration")),
             qPrintable(check.message));
    QVERIFY2(check.message.contains(
                 QStringLiteral("(finite difference of the lengths) exceeds the limit 50 mm/s^2")),
             qPrintable(check.message));
    QVERIFY(std::abs(check.violation->value) > 50.0);
}

void TestMotionFile::refusesBadPlans()
{
    Exported e = planExample(QStringLiteral("paper-table3.json"));
    QString error;
    // Rates out of range.
    for (double rate : {9.99, 1000.5, std::nan("")}) {
        QVERIFY(!buildMotion(e.project, e.input, e.result, rate, std::nullopt,
                             QStringLiteral("p.json"), &error));
        QVERIFY2(error.startsWith(QStringLiteral("p.json: the sample rate must be 10-1000 Hz")),
                 qPrintable(error));
    }
    // An infeasible plan.
    planner::PlanResult infeasible = e.result;
    infeasible.status = planner::PlanStatus::Infeasible;
    infeasible.message = "cylinder 2 too fast";
    QVERIFY(!buildMotion(e.project, e.input, infeasible, 100.0, std::nullopt,
                         QStringLiteral("p.json"), &error));
    QVERIFY2(error.contains(QStringLiteral("infeasible and is not exported")), qPrintable(error));
    // A plan that says Ok but does not verify against the input's limits.
    planner::PlanInput tighter = e.input;
    tighter.limits.velocity[1] = 10.0;
    QVERIFY(!buildMotion(e.project, tighter, e.result, 100.0, std::nullopt,
                         QStringLiteral("p.json"), &error));
    QVERIFY2(error.contains(QStringLiteral("fails verification and is not exported: cylinder 2"),
                            Qt::CaseInsensitive),
             qPrintable(error));
}

void TestMotionFile::failedWriteLeavesNothing()
{
    QTemporaryDir dir;
    QString error;
    const QString path = dir.filePath(QStringLiteral("missing/m.json"));
    QVERIFY(!writeFileAtomically(path, "x", &error));
    QVERIFY2(error.startsWith(path + QStringLiteral(": cannot write the file")), qPrintable(error));
    QCOMPARE(QDir(dir.path()).entryList(QDir::NoDotAndDotDot | QDir::AllEntries), QStringList());
    // A glTF without a scene is refused before anything is written.
    const Exported e = planExample(QStringLiteral("paper-table3.json"));
    Motion unlinked = *e.motion;
    unlinked.scene.reset();
    QVERIFY(!exportGltf(unlinked, dir.filePath(QStringLiteral("m.glb")), &error));
    QVERIFY2(error.contains(QStringLiteral("needs a scene")), qPrintable(error));
    QCOMPARE(QDir(dir.path()).entryList(QDir::NoDotAndDotDot | QDir::AllEntries), QStringList());
}

void TestMotionFile::gltfReimports()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("surf.glb"));
    const Exported e = planExample(QStringLiteral("surf-waves.json"));
    QString error;
    QVERIFY2(exportGltf(*e.motion, path, &error), qPrintable(error));

    Assimp::Importer importer;
    const aiScene *scene = importer.ReadFile(QFile::encodeName(path).toStdString(), 0);
    QVERIFY2(scene, importer.GetErrorString());
    QVERIFY(scene->mRootNode->FindNode("surfboard"));
    QVERIFY(scene->mRootNode->FindNode("wave_crest"));
    QVERIFY(scene->mNumMeshes >= 4);
    // The scene's own animation and the platform's, found by its name.
    QCOMPARE(scene->mNumAnimations, 2u);
    const aiAnimation *animation = scene->mAnimations[1];
    QCOMPARE(QString::fromUtf8(animation->mName.C_Str()), QLatin1String(kPlatformAnimationName));
    QCOMPARE(animation->mNumChannels, 1u);
    const aiNodeAnim *channel = animation->mChannels[0];
    QCOMPARE(QString::fromUtf8(channel->mNodeName.C_Str()), QStringLiteral("surfboard"));
    const unsigned count = unsigned(e.motion->samples().size());
    QCOMPARE(channel->mNumPositionKeys, count);
    QCOMPARE(channel->mNumRotationKeys, count);
    const double ticks = animation->mTicksPerSecond > 0 ? animation->mTicksPerSecond : 1.0;
    // Key times are 32-bit floats in glTF.
    QVERIFY2(std::abs(animation->mDuration / ticks - e.result.totalTime) < 1e-5,
             qPrintable(QString::number(animation->mDuration / ticks)));
    QVERIFY(std::abs(channel->mPositionKeys[count - 1].mTime / ticks - e.result.totalTime) < 1e-5);
    QVERIFY(std::abs(channel->mPositionKeys[1].mTime / ticks - 0.01) < 1e-6);

    // The poses are the plan's: at the second via point (z = 20 mm, roll 3, pitch -6 deg) the
    // board is 20 mm higher (glTF y up, metres) than at rest, found by forward kinematics.
    const auto poses = platformPoses(*e.motion, &error);
    QVERIFY2(poses, qPrintable(error));
    const double cueTime = e.motion->scene->cues[0].time; // "wave rises", via point 2
    std::size_t k = 0;
    while (k + 1 < e.motion->samples().size() && e.motion->samples().time(k + 1) <= cueTime)
        ++k;
    const planner::Pose &p = (*poses)[k];
    const auto lengths = planner::legLengths(e.motion->platform.geometry, p);
    for (int j = 0; j < planner::kCylinders; ++j)
        QVERIFY(std::abs(lengths[j] - e.motion->samples()[k].position[j]) < 1e-8);
    const double rest = channel->mPositionKeys[0].mValue.y;
    QVERIFY(std::abs(rest - 0.45) < 1e-6);
    const double dt = cueTime - e.motion->samples().time(k);
    QVERIFY2(std::abs(channel->mPositionKeys[k].mValue.y - rest - p.z / 1000.0) < 1e-6,
             "translation key");
    QVERIFY(dt < 0.01);
    QVERIFY(std::abs(p.z - 20.0) < 0.1 * 1000.0 * dt + 0.05);
    QVERIFY(std::abs(p.pitch * 180.0 / std::numbers::pi + 6.0) < 0.05 + 100.0 * dt);

    // And the verifier accepts it.
    const MotionCheck check = verifyMotionFile(path);
    QVERIFY2(check.ok, qPrintable(check.message));
    QCOMPARE(check.kind, QStringLiteral("gltf"));
}

QTEST_GUILESS_MAIN(TestMotionFile)
#include "tst_motion_file.moc"
