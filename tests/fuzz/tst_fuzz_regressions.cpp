// Every input the fuzz targets found a fault with (tests/fuzz/regressions/<target>/), and every
// seed of their corpus (tests/fuzz/corpus/<target>/), fed to the same reader as the fuzz target
// feeds it, in every build (GCC's too, without libFuzzer): each is read or refused with a
// message, never a crash. Under the sanitizer presets a leak or a memory error fails it too.
#include "fuzz_support.h"

#include <QDir>
#include <QFile>
#include <QTest>

class FuzzRegressions : public QObject
{
    Q_OBJECT

private slots:
    void replay_data()
    {
        QTest::addColumn<QString>("target");
        QTest::addColumn<QString>("path");
        int seeds = 0;
        for (const bs::fuzz::Target &target : bs::fuzz::targets()) {
            const QString name = QString::fromLatin1(target.name);
            for (const char *kind : {"regressions", "corpus"}) {
                const QDir dir(QStringLiteral(BS_SOURCE_DIR "/tests/fuzz/%1/%2")
                                   .arg(QLatin1String(kind), name));
                const QStringList files = dir.entryList(QDir::Files, QDir::Name);
                seeds += int(files.size());
                for (const QString &file : files) {
                    QTest::addRow("%s/%s/%s", kind, target.name, qPrintable(file))
                        << name << dir.filePath(file);
                }
            }
        }
        QVERIFY2(seeds > 0, "no committed inputs found under tests/fuzz");
    }

    void replay()
    {
        QFETCH(QString, target);
        QFETCH(QString, path);
        const bs::fuzz::Target *reader = bs::fuzz::target(qPrintable(target));
        QVERIFY(reader);
        QFile file(path);
        QVERIFY2(file.open(QIODevice::ReadOnly), qPrintable(path));
        const QString problem = reader->read(file.readAll());
        QVERIFY2(problem.isEmpty(), qPrintable(path + QStringLiteral(": ") + problem));
    }
};

QTEST_GUILESS_MAIN(FuzzRegressions)
#include "tst_fuzz_regressions.moc"
