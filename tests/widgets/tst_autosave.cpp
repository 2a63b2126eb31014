// Autosave and recovery (issue 14): the window copies an edited document to a recovery file in
// the data folder, never over the user's file; a clean close or a save leaves none; the next start
// offers what a crash left (also of a window process really killed with SIGKILL), recovering marks
// it modified and keeps the original file untouched, declining removes it; a change of the file by
// another program is noticed, and a save over a newer file asks first.
//
// Every test has its own data and settings folders (XDG_DATA_HOME, QSettings::setPath), which the
// child processes share. The autosave delay is 0.1 s here (a preference, as a user sets it).
#include "autosaver.h"
#include "disk_watcher.h"
#include "model/atomic_file.h"
#include "model/document.h"
#include "model/recovery.h"
#include "preferences_dialog.h"
#include "recovery_dialog.h"
#include "widgets/main_window.h"
#include "widgets/preferences.h"
#include "window_fixture.h"

#include <QApplication>
#include <QDialogButtonBox>
#include <QDir>
#include <QFile>
#include <QFileSystemWatcher>
#include <QLabel>
#include <QMessageBox>
#include <QPointer>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTextStream>
#include <QTimer>
#include <QTreeWidget>
#include <QUndoStack>

#include <cstring>
#include <functional>
#include <memory>

using namespace bs;
using namespace bs::widgets;
using namespace Qt::StringLiterals;
using testing_support::whenModal;

namespace {

constexpr int kAutosaveDelayMs = 100;
//! Generous for a loaded machine: a wait ends as soon as its condition holds.
constexpr int kWaitMs = 30000;

void setNames()
{
    // As the program names itself (app/src/window.cpp): the same data and settings folders.
    QCoreApplication::setOrganizationName(u"balance-studio"_s);
    QCoreApplication::setApplicationName(u"balance-studio"_s);
}

QByteArray contents(const QString &path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

QStringList recoveryFiles()
{
    return QDir(recoveryFolder()).entryList({u"*.recovery"_s}, QDir::Files);
}

//! Every file of the recovery folder with its bytes.
QMap<QString, QByteArray> recoveryFolderSnapshot()
{
    QMap<QString, QByteArray> files;
    const QDir dir(recoveryFolder());
    for (const QString &name : dir.entryList(QDir::Files))
        files.insert(name, contents(dir.filePath(name)));
    return files;
}

//! A small project on disk: two workspace via points (home and 20 mm up), T = 4 s.
QString writeProject(const QTemporaryDir &dir, const QString &name)
{
    QString error;
    Project project = *Document::newProject(u"g-balance"_s, &error);
    const QString path = dir.filePath(name);
    if (!saveProject(project, path, &error))
        qWarning() << error;
    return path;
}

//! The edits a user makes: via point 2 from z = 20 to 35 mm, and a third via point.
void edit(Document *document)
{
    document->setCell(1, 2, 35.0);
    document->insertRows(2, {Row{0, 0, 10, 0, 0, 0}});
}

bool hasEdits(const Project &project)
{
    return project.viaPoints.size() == 3 && project.viaPoints[1][2] == 35.0 &&
           project.viaPoints[2][2] == 10.0;
}

std::unique_ptr<MainWindow> autosavingWindow()
{
    auto window = std::make_unique<MainWindow>();
    window->setAutoReplan(false);
    window->setAutosaveEnabled(true);
    return window;
}

QAction *saveAction(MainWindow &window)
{
    for (QAction *a : window.findChildren<QAction *>())
        if (a->shortcut() == QKeySequence(QKeySequence::Save))
            return a;
    return nullptr;
}

//! Another program rewrites `path` atomically (as an editor or a script does): the via points
//! become home and z = `z` mm.
void changeOnDisk(const QString &path, double z)
{
    QString error;
    Project project = *loadProject(path, &error);
    project.viaPoints = {Row{0, 0, 0, 0, 0, 0}, Row{0, 0, z, 0, 0, 0}};
    QVERIFY2(writeFileAtomically(path, serializeProject(project), &error), qPrintable(error));
}

//! The child process of aKilledWindowIsOfferedAtTheNextStart: a real window on `project`, edited,
//! autosaving, running until it is killed.
int editingChild(const QString &project)
{
    setNames();
    auto window = autosavingWindow();
    QString error;
    if (!window->openFile(project, &error)) {
        QTextStream(stderr) << error << Qt::endl;
        return 1;
    }
    window->show();
    edit(window->document());
    return QApplication::exec();
}

} // namespace

class TestAutosave : public QObject
{
    Q_OBJECT
private slots:
    void init();
    void cleanup();

    void autosaveWritesACopyAfterAChange();
    void aRelativePathIsRecordedWhole();
    void aCleanCloseLeavesNoRecoveryFile_data();
    void aCleanCloseLeavesNoRecoveryFile();
    void aSaveRemovesTheRecoveryFile();
    void undoToWhatWasSavedRemovesIt();
    void twoWindowsWriteTwoFiles();
    void aLeftoverIsOfferedAndRecovered();
    void anUntitledDocumentIsRecovered();
    void decliningRemovesTheRecoveryFile();
    void recoverSomeDiscardTheRest();
    void decideLaterKeepsThemForTheNextStart();
    void aKilledWindowIsOfferedAtTheNextStart();
    void anUnmodifiedDocumentFollowsItsFile();
    void aModifiedDocumentIsOfferedForReload();
    void ourOwnSaveIsNotAChangeOnDisk();
    void savingOverANewerFileAsksFirst();
    void preferencesSetTheDelay();

private:
    std::unique_ptr<QTemporaryDir> m_data, m_config, m_files;
};

void TestAutosave::init()
{
    m_data = std::make_unique<QTemporaryDir>();
    m_config = std::make_unique<QTemporaryDir>();
    m_files = std::make_unique<QTemporaryDir>();
    QVERIFY(m_data->isValid() && m_config->isValid() && m_files->isValid());
    // QStandardPaths reads XDG_DATA_HOME at every call: each test has its own recovery folder.
    qputenv("XDG_DATA_HOME", m_data->path().toLocal8Bit());
    qputenv("XDG_CONFIG_HOME", m_config->path().toLocal8Bit());
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, m_config->path());
    QVERIFY(recoveryFolder().startsWith(m_data->path()));
    Preferences preferences;
    preferences.autosaveDelayMs = kAutosaveDelayMs;
    preferences.save();
    QSettings().sync();
}

void TestAutosave::cleanup()
{
    m_files.reset();
    m_config.reset();
    m_data.reset();
}

void TestAutosave::autosaveWritesACopyAfterAChange()
{
    const QString path = writeProject(*m_files, u"walk.json"_s);
    const QByteArray original = contents(path);
    auto window = autosavingWindow();
    QVERIFY(window->openFile(path));
    QVERIFY(window->recoveryFilePath().isEmpty()); // nothing to recover yet
    QSignalSpy autosaved(window.get(), &MainWindow::autosaved);
    const QDateTime before = QDateTime::currentDateTimeUtc();
    edit(window->document());
    const QDateTime after = QDateTime::currentDateTimeUtc();
    QVERIFY(autosaved.wait(kWaitMs));
    QCOMPARE(autosaved.first().at(0).toBool(), true);

    // In the data folder, not beside the user's file, which is untouched.
    const QString recovery = window->recoveryFilePath();
    QVERIFY(QFile::exists(recovery));
    QCOMPARE(QFileInfo(recovery).absolutePath(), QDir(recoveryFolder()).absolutePath());
    QCOMPARE(QDir(m_files->path()).entryList(QDir::Files), QStringList{u"walk.json"_s});
    QCOMPARE(contents(path), original);

    // What the offer needs, and the edits.
    QString error;
    const auto info = readRecoveryInfo(recovery, &error);
    QVERIFY2(info, qPrintable(error));
    QCOMPARE(info->originalPath, path);
    QCOMPARE(info->displayName, u"walk.json"_s);
    QVERIFY(info->changedAt >= before.addMSecs(-1) && info->changedAt <= after.addMSecs(1));
    QCOMPARE(info->original, DiskStamp::of(path));
    const auto project = readRecoveryProject(recovery, &error);
    QVERIFY2(project, qPrintable(error));
    QVERIFY(hasEdits(*project));

    // A later edit goes out too.
    window->document()->setCell(0, 0, 5.0);
    QVERIFY(autosaved.wait(kWaitMs));
    QCOMPARE(readRecoveryProject(recovery, &error)->viaPoints[0][0], 5.0);
    QCOMPARE(contents(path), original);
    window->document()->undoStack()->setClean();
}

void TestAutosave::aRelativePathIsRecordedWhole()
{
    // `balance-studio walk.json`: the next start may run in another folder.
    const QString path = writeProject(*m_files, u"walk.json"_s);
    const QString folder = QDir::currentPath();
    QVERIFY(QDir::setCurrent(m_files->path()));
    auto window = autosavingWindow();
    const bool opened = window->openFile(u"walk.json"_s);
    QVERIFY(QDir::setCurrent(folder));
    QVERIFY(opened);
    QSignalSpy autosaved(window.get(), &MainWindow::autosaved);
    edit(window->document());
    QVERIFY(autosaved.wait(kWaitMs));
    const auto info = readRecoveryInfo(window->recoveryFilePath(), nullptr);
    QVERIFY(info);
    QCOMPARE(info->originalPath, path);
    QCOMPARE(info->original, DiskStamp::of(path));
    QVERIFY(info->original.exists());
    window->document()->undoStack()->setClean();
}

void TestAutosave::aCleanCloseLeavesNoRecoveryFile_data()
{
    QTest::addColumn<bool>("save");
    QTest::newRow("saved") << true;
    QTest::newRow("don't save") << false;
}

void TestAutosave::aCleanCloseLeavesNoRecoveryFile()
{
    QFETCH(bool, save);
    const QString path = writeProject(*m_files, u"walk.json"_s);
    const QByteArray original = contents(path);
    auto window = autosavingWindow();
    QVERIFY(window->openFile(path));
    window->show();
    QSignalSpy autosaved(window.get(), &MainWindow::autosaved);
    edit(window->document());
    QVERIFY(autosaved.wait(kWaitMs));
    const QString recovery = window->recoveryFilePath();
    QVERIFY(QFile::exists(recovery));

    bool asked = false;
    whenModal([&](QWidget *dialog) {
        asked = true;
        auto *box = qobject_cast<QMessageBox *>(dialog);
        QVERIFY(box);
        box->button(save ? QMessageBox::Save : QMessageBox::Discard)->click();
    });
    QVERIFY(window->close());
    QVERIFY(asked);
    window.reset();
    QTRY_VERIFY_WITH_TIMEOUT(!QFile::exists(recovery), kWaitMs);
    // Nothing else either: no lock, nothing offered at the next start.
    QCOMPARE(QDir(recoveryFolder()).entryList(QDir::Files), QStringList());
    QVERIFY(RecoverySlot::leftovers(recoveryFolder()).empty());
    if (save)
        QVERIFY(hasEdits(*loadProject(path, nullptr)));
    else
        QCOMPARE(contents(path), original);
}

void TestAutosave::aSaveRemovesTheRecoveryFile()
{
    const QString path = writeProject(*m_files, u"walk.json"_s);
    auto window = autosavingWindow();
    QVERIFY(window->openFile(path));
    QSignalSpy autosaved(window.get(), &MainWindow::autosaved);
    edit(window->document());
    QVERIFY(autosaved.wait(kWaitMs));
    const QString recovery = window->recoveryFilePath();
    QVERIFY(QFile::exists(recovery));
    QAction *save = saveAction(*window);
    QVERIFY(save);
    save->trigger(); // no question: the file is as the window read it
    QVERIFY(window->document()->isClean());
    QTRY_VERIFY_WITH_TIMEOUT(!QFile::exists(recovery), kWaitMs);
    QVERIFY(hasEdits(*loadProject(path, nullptr)));
    // The next change writes a recovery file again.
    window->document()->setCell(0, 0, 5.0);
    QVERIFY(autosaved.wait(kWaitMs));
    QVERIFY(QFile::exists(window->recoveryFilePath()));
    window->document()->undoStack()->setClean();
}

void TestAutosave::undoToWhatWasSavedRemovesIt()
{
    const QString path = writeProject(*m_files, u"walk.json"_s);
    auto window = autosavingWindow();
    QVERIFY(window->openFile(path));
    QSignalSpy autosaved(window.get(), &MainWindow::autosaved);
    window->document()->setCell(1, 2, 35.0);
    QVERIFY(autosaved.wait(kWaitMs));
    const QString recovery = window->recoveryFilePath();
    QVERIFY(QFile::exists(recovery));
    window->document()->undoStack()->undo();
    QVERIFY(window->document()->isClean());
    QTRY_VERIFY_WITH_TIMEOUT(!QFile::exists(recovery), kWaitMs);
}

void TestAutosave::twoWindowsWriteTwoFiles()
{
    const QString path = writeProject(*m_files, u"walk.json"_s);
    auto first = autosavingWindow();
    auto second = autosavingWindow();
    QVERIFY(first->openFile(path));
    QVERIFY(second->openFile(path)); // the same file in two windows: still two recovery files
    QSignalSpy firstSaved(first.get(), &MainWindow::autosaved);
    QSignalSpy secondSaved(second.get(), &MainWindow::autosaved);
    first->document()->setCell(1, 2, 35.0);
    second->document()->setCell(1, 2, 45.0);
    QVERIFY(firstSaved.wait(kWaitMs));
    QTRY_COMPARE_WITH_TIMEOUT(secondSaved.count(), 1, kWaitMs);
    QVERIFY(first->recoveryFilePath() != second->recoveryFilePath());
    QCOMPARE(recoveryFiles().size(), 2);
    QString error;
    QCOMPARE(readRecoveryProject(first->recoveryFilePath(), &error)->viaPoints[1][2], 35.0);
    QCOMPARE(readRecoveryProject(second->recoveryFilePath(), &error)->viaPoints[1][2], 45.0);
    // Both windows still run: neither file is anybody's leftover.
    QVERIFY(RecoverySlot::leftovers(recoveryFolder()).empty());
    first->document()->undoStack()->setClean();
    second->document()->undoStack()->setClean();
}

void TestAutosave::aLeftoverIsOfferedAndRecovered()
{
    const QString path = writeProject(*m_files, u"walk.json"_s);
    const QByteArray original = contents(path);
    QString recovery;
    QDateTime changedAt;
    {
        // A window that ends without closing (as at a crash): its recovery file stays.
        auto crashed = autosavingWindow();
        QVERIFY(crashed->openFile(path));
        QSignalSpy autosaved(crashed.get(), &MainWindow::autosaved);
        edit(crashed->document());
        QVERIFY(autosaved.wait(kWaitMs));
        recovery = crashed->recoveryFilePath();
        changedAt = readRecoveryInfo(recovery, nullptr)->changedAt;
    }
    QVERIFY(QFile::exists(recovery));

    auto window = autosavingWindow();
    QVERIFY(window->offerRecovery());
    auto *dialog = window->findChild<RecoveryDialog *>();
    QVERIFY(dialog);
    QTRY_VERIFY(dialog->isVisible());
    QCOMPARE(dialog->list()->topLevelItemCount(), 1);
    QTreeWidgetItem *item = dialog->list()->topLevelItem(0);
    QCOMPARE(item->text(0), u"walk.json"_s);
    QCOMPARE(item->text(1), QLocale().toString(changedAt.toLocalTime(), QLocale::ShortFormat));
    QCOMPARE(item->text(2), QDir::toNativeSeparators(path));
    QCOMPARE(item->checkState(0), Qt::Checked);
    dialog->recoverButton()->click();

    // Recovered: the edits, modified, the original path for Save, the original file untouched.
    Document *document = window->document();
    QVERIFY(hasEdits(document->project()));
    QVERIFY(!document->isClean());
    QVERIFY(window->isWindowModified());
    QCOMPARE(document->filePath(), path);
    QCOMPARE(contents(path), original);
    QVERIFY(window->statusBar()->currentMessage().contains(u"walk.json"_s));
    // The leftover is this window's recovery file now; a save writes the original and removes
    // it.
    QCOMPARE(window->recoveryFilePath(), recovery);
    QVERIFY(QFile::exists(recovery));
    saveAction(*window)->trigger();
    QVERIFY(document->isClean());
    QVERIFY(hasEdits(*loadProject(path, nullptr)));
    QTRY_VERIFY_WITH_TIMEOUT(!QFile::exists(recovery), kWaitMs);
}

void TestAutosave::anUntitledDocumentIsRecovered()
{
    QString recovery;
    {
        auto crashed = autosavingWindow(); // a new document, never saved
        QVERIFY(crashed->document()->filePath().isEmpty());
        QSignalSpy autosaved(crashed.get(), &MainWindow::autosaved);
        edit(crashed->document());
        QVERIFY(autosaved.wait(kWaitMs));
        recovery = crashed->recoveryFilePath();
    }
    auto window = autosavingWindow();
    QVERIFY(window->offerRecovery());
    auto *dialog = window->findChild<RecoveryDialog *>();
    QVERIFY(dialog);
    QCOMPARE(dialog->list()->topLevelItemCount(), 1);
    QCOMPARE(dialog->list()->topLevelItem(0)->text(0), u"Untitled"_s);
    QCOMPARE(dialog->list()->topLevelItem(0)->text(2), u"not saved yet"_s);
    dialog->recoverButton()->click();
    QVERIFY(hasEdits(window->document()->project()));
    QVERIFY(!window->document()->isClean());
    QVERIFY(window->document()->filePath().isEmpty()); // Save asks for a name
    QCOMPARE(window->recoveryFilePath(), recovery);
    window->document()->undoStack()->setClean();
}

void TestAutosave::decliningRemovesTheRecoveryFile()
{
    const QString path = writeProject(*m_files, u"walk.json"_s);
    const QByteArray original = contents(path);
    QString recovery;
    {
        auto crashed = autosavingWindow();
        QVERIFY(crashed->openFile(path));
        QSignalSpy autosaved(crashed.get(), &MainWindow::autosaved);
        edit(crashed->document());
        QVERIFY(autosaved.wait(kWaitMs));
        recovery = crashed->recoveryFilePath();
    }
    auto window = autosavingWindow();
    QVERIFY(window->offerRecovery());
    auto *dialog = window->findChild<RecoveryDialog *>();
    QVERIFY(dialog);
    dialog->discardAllButton()->click();
    QVERIFY(!QFile::exists(recovery));
    QTRY_COMPARE(QDir(recoveryFolder()).entryList(QDir::Files), QStringList()); // its lock too
    QVERIFY(window->document()->isClean());
    QVERIFY(window->document()->filePath().isEmpty()); // the window's new document, untouched
    QCOMPARE(contents(path), original);
    QVERIFY(!window->offerRecovery()); // nothing at the next start
}

void TestAutosave::recoverSomeDiscardTheRest()
{
    const QString walk = writeProject(*m_files, u"walk.json"_s);
    const QString sway = writeProject(*m_files, u"sway.json"_s);
    QMap<QString, QString> recovery;
    {
        auto a = autosavingWindow();
        auto b = autosavingWindow();
        QVERIFY(a->openFile(walk));
        QVERIFY(b->openFile(sway));
        QSignalSpy aSaved(a.get(), &MainWindow::autosaved);
        QSignalSpy bSaved(b.get(), &MainWindow::autosaved);
        edit(a->document());
        edit(b->document());
        QTRY_VERIFY_WITH_TIMEOUT(aSaved.count() == 1 && bSaved.count() == 1, kWaitMs);
        recovery.insert(u"walk.json"_s, a->recoveryFilePath());
        recovery.insert(u"sway.json"_s, b->recoveryFilePath());
    }
    auto window = autosavingWindow();
    QVERIFY(window->openFile(walk)); // the window shows a file: recovered documents open beside
    QVERIFY(window->offerRecovery());
    auto *dialog = window->findChild<RecoveryDialog *>();
    QVERIFY(dialog);
    QCOMPARE(dialog->list()->topLevelItemCount(), 2);
    for (int i = 0; i < 2; ++i) {
        QTreeWidgetItem *item = dialog->list()->topLevelItem(i);
        if (item->text(0) == u"sway.json"_s)
            item->setCheckState(0, Qt::Unchecked);
    }
    const QWidgetList widgets = QApplication::topLevelWidgets();
    const QSet<QWidget *> before(widgets.cbegin(), widgets.cend());
    dialog->recoverButton()->click();
    QVERIFY(!QFile::exists(recovery[u"sway.json"_s])); // discarded
    QVERIFY(QFile::exists(recovery[u"walk.json"_s]));  // the recovered window's now
    QVERIFY(window->document()->isClean());            // this window keeps its own file
    MainWindow *opened = nullptr;
    for (QWidget *w : QApplication::topLevelWidgets())
        if (auto *m = qobject_cast<MainWindow *>(w); m && !before.contains(m) && m->isVisible())
            opened = m;
    QVERIFY(opened);
    QCOMPARE(opened->document()->filePath(), walk);
    QVERIFY(hasEdits(opened->document()->project()));
    QVERIFY(!opened->document()->isClean());
    QCOMPARE(opened->recoveryFilePath(), recovery[u"walk.json"_s]);
    QVERIFY(opened->testAttribute(Qt::WA_DeleteOnClose));
    opened->document()->undoStack()->setClean();
    const QPointer<MainWindow> guard(opened);
    QVERIFY(opened->close());
    QTRY_VERIFY(!guard); // deleted on close, its lock with it
    QCOMPARE(QDir(recoveryFolder()).entryList(QDir::Files), QStringList());
}

void TestAutosave::decideLaterKeepsThemForTheNextStart()
{
    QString recovery;
    QByteArray bytes;
    {
        auto crashed = autosavingWindow();
        QSignalSpy autosaved(crashed.get(), &MainWindow::autosaved);
        edit(crashed->document());
        QVERIFY(autosaved.wait(kWaitMs));
        recovery = crashed->recoveryFilePath();
        bytes = contents(recovery);
    }
    {
        auto window = autosavingWindow();
        QVERIFY(window->offerRecovery());
        auto *dialog = window->findChild<RecoveryDialog *>();
        QVERIFY(dialog);
        // While it is offered here, no other window or process offers it too.
        QVERIFY(RecoverySlot::leftovers(recoveryFolder()).empty());
        dialog->laterButton()->click();
        QVERIFY(window->document()->isClean());
        QCOMPARE(contents(recovery), bytes);
    }
    auto next = autosavingWindow();
    QVERIFY(next->offerRecovery());
    QCOMPARE(next->findChild<RecoveryDialog *>()->list()->topLevelItemCount(), 1);
}

void TestAutosave::aKilledWindowIsOfferedAtTheNextStart()
{
    const QString path = writeProject(*m_files, u"walk.json"_s);
    const QByteArray original = contents(path);
    QProcess child;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(u"XDG_DATA_HOME"_s, m_data->path());
    env.insert(u"XDG_CONFIG_HOME"_s, m_config->path());
    env.insert(u"QT_QPA_PLATFORM"_s, u"offscreen"_s);
    child.setProcessEnvironment(env);
    child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    child.start(QCoreApplication::applicationFilePath(), {u"--editing-child"_s, path});
    QVERIFY2(child.waitForStarted(kWaitMs), qPrintable(child.errorString()));
    // The child's autosave: the file appears whole (it is renamed into place).
    QTRY_VERIFY_WITH_TIMEOUT(!recoveryFiles().isEmpty() || child.state() != QProcess::Running,
                             kWaitMs);
    QCOMPARE(child.state(), QProcess::Running);
    QCOMPARE(recoveryFiles().size(), 1);
    // A live window's file is nobody's leftover.
    QVERIFY(RecoverySlot::leftovers(recoveryFolder()).empty());
    child.kill(); // SIGKILL
    QVERIFY(child.waitForFinished(kWaitMs));
    QCOMPARE(child.exitStatus(), QProcess::CrashExit);
    QCOMPARE(contents(path), original);

    // The command line and the headless screenshot neither offer it nor autosave: the folder,
    // the dead process's lock included, is as the kill left it.
    const auto left = recoveryFolderSnapshot();
    QCOMPARE(left.size(), 2); // the recovery file and its stale lock
    for (const QStringList &arguments :
         {QStringList{u"--plan"_s, path},
          QStringList{u"--screenshot"_s, m_files->filePath(u"shot.png"_s), path}}) {
        QProcess run;
        run.setProcessEnvironment(env);
        run.start(QStringLiteral(BS_APP_BINARY), arguments);
        QVERIFY(run.waitForFinished(kWaitMs * 4));
        QCOMPARE(run.exitCode(), 0);
        QCOMPARE(recoveryFolderSnapshot(), left);
    }

    // The next start offers it, with the edits.
    auto window = autosavingWindow();
    QVERIFY(window->offerRecovery());
    auto *dialog = window->findChild<RecoveryDialog *>();
    QVERIFY(dialog);
    QCOMPARE(dialog->list()->topLevelItemCount(), 1);
    QCOMPARE(dialog->list()->topLevelItem(0)->text(0), u"walk.json"_s);
    QVERIFY(!dialog->list()->topLevelItem(0)->text(1).isEmpty());
    dialog->recoverButton()->click();
    QVERIFY(hasEdits(window->document()->project()));
    QVERIFY(!window->document()->isClean());
    QCOMPARE(window->document()->filePath(), path);
    QCOMPARE(contents(path), original);
    window->document()->undoStack()->setClean();
}

void TestAutosave::anUnmodifiedDocumentFollowsItsFile()
{
    const QString path = writeProject(*m_files, u"walk.json"_s);
    auto window = autosavingWindow();
    QVERIFY(window->openFile(path));
    // Replaced atomically (a new file under the name): noticed, and again the next time.
    for (double z : {25.0, 30.0}) {
        changeOnDisk(path, z);
        QTRY_COMPARE_WITH_TIMEOUT(window->document()->project().viaPoints[1][2], z, kWaitMs);
        QVERIFY(window->document()->isClean());
        QVERIFY(window->diskNoticeText().isEmpty()); // nothing to decide
        QVERIFY(window->statusBar()->currentMessage().contains(u"reloaded"_s));
    }
    // Written in place (truncated and rewritten, another kind of writer).
    QString error;
    Project project = *loadProject(path, &error);
    project.viaPoints[1][2] = 40.0;
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
    file.write(serializeProject(project));
    file.close();
    QTRY_COMPARE_WITH_TIMEOUT(window->document()->project().viaPoints[1][2], 40.0, kWaitMs);
}

void TestAutosave::aModifiedDocumentIsOfferedForReload()
{
    const QString path = writeProject(*m_files, u"walk.json"_s);
    auto window = autosavingWindow();
    QVERIFY(window->openFile(path));
    window->show();
    window->document()->setCell(0, 0, 5.0); // a change of the user's
    changeOnDisk(path, 25.0);
    QTRY_VERIFY_WITH_TIMEOUT(!window->diskNoticeText().isEmpty(), kWaitMs);
    QVERIFY(window->diskNoticeText().contains(u"walk.json"_s));
    QVERIFY(window->diskNoticeText().contains(u"another program"_s));
    QCOMPARE(window->document()->project().viaPoints[0][0], 5.0); // nothing lost meanwhile
    QVERIFY(window->reloadButton()->isVisible());
    window->reloadButton()->click();
    QCOMPARE(window->document()->project().viaPoints[1][2], 25.0);
    QCOMPARE(window->document()->project().viaPoints[0][0], 0.0);
    QVERIFY(window->document()->isClean());
    QVERIFY(window->diskNoticeText().isEmpty());

    // Deleted: said, nothing to reload.
    window->document()->setCell(0, 0, 5.0);
    QVERIFY(QFile::remove(path));
    QTRY_VERIFY_WITH_TIMEOUT(window->diskNoticeText().contains(u"deleted"_s), kWaitMs);
    QVERIFY(!window->reloadButton()->isVisible());
    window->document()->undoStack()->setClean();
}

void TestAutosave::ourOwnSaveIsNotAChangeOnDisk()
{
    const QString path = writeProject(*m_files, u"walk.json"_s);
    auto window = autosavingWindow();
    QVERIFY(window->openFile(path));
    auto *watcher = window->findChild<DiskWatcher *>();
    QVERIFY(watcher);
    auto *fileWatcher = watcher->findChild<QFileSystemWatcher *>({}, Qt::FindDirectChildrenOnly);
    auto *settle = watcher->findChild<QTimer *>(u"settleTimer"_s);
    QVERIFY(fileWatcher && settle);
    QSignalSpy notified(fileWatcher, &QFileSystemWatcher::directoryChanged);
    QSignalSpy reported(watcher, &DiskWatcher::changedOnDisk);
    window->document()->setCell(1, 2, 35.0);
    saveAction(*window)->trigger();
    window->document()->setCell(0, 0, 5.0); // modified again: a report would show the notice
    // The save's own notification arrives and settles without a report.
    QVERIFY(notified.wait(kWaitMs));
    QTRY_VERIFY_WITH_TIMEOUT(!settle->isActive(), kWaitMs);
    QCOMPARE(reported.count(), 0);
    QVERIFY(window->diskNoticeText().isEmpty());
    // The watch survived the atomic save: another program's change is still noticed.
    changeOnDisk(path, 25.0);
    QVERIFY(reported.wait(kWaitMs));
    QTRY_VERIFY(!window->diskNoticeText().isEmpty());
    window->document()->undoStack()->setClean();
}

void TestAutosave::savingOverANewerFileAsksFirst()
{
    const QString path = writeProject(*m_files, u"walk.json"_s);
    auto window = autosavingWindow();
    QVERIFY(window->openFile(path));
    window->show();
    window->document()->setCell(0, 0, 5.0);
    changeOnDisk(path, 25.0);
    QTRY_VERIFY_WITH_TIMEOUT(!window->diskNoticeText().isEmpty(), kWaitMs);
    window->findChild<QPushButton *>(u"dismissDiskButton"_s)->click(); // keep my changes
    QVERIFY(window->diskNoticeText().isEmpty());
    const QByteArray theirs = contents(path);

    // Cancel: their file stays.
    QString question;
    whenModal([&](QWidget *dialog) {
        auto *box = qobject_cast<QMessageBox *>(dialog);
        QVERIFY(box);
        question = box->text();
        box->button(QMessageBox::Cancel)->click();
    });
    saveAction(*window)->trigger();
    QVERIFY(question.contains(u"walk.json"_s));
    QVERIFY(question.contains(u"another program"_s));
    QCOMPARE(contents(path), theirs);
    QVERIFY(!window->document()->isClean());

    // Save over it: ours is written, and the next save asks nothing.
    whenModal([](QWidget *dialog) {
        auto *box = qobject_cast<QMessageBox *>(dialog);
        QVERIFY(box);
        for (QAbstractButton *b : box->buttons())
            if (box->buttonRole(b) == QMessageBox::AcceptRole)
                b->click();
    });
    saveAction(*window)->trigger();
    QVERIFY(window->document()->isClean());
    QCOMPARE(loadProject(path, nullptr)->viaPoints[0][0], 5.0);
    window->document()->setCell(0, 0, 6.0);
    saveAction(*window)->trigger(); // a question here would never be answered
    QCOMPARE(loadProject(path, nullptr)->viaPoints[0][0], 6.0);
}

void TestAutosave::preferencesSetTheDelay()
{
    // The setting as a user makes it, read back; out of range falls back to 30 s.
    Preferences preferences = Preferences::load();
    QCOMPARE(preferences.autosaveDelayMs, kAutosaveDelayMs);
    QSettings().setValue(u"recovery/autosaveDelayMs"_s, 10);
    QCOMPARE(Preferences::load().autosaveDelayMs, 30000);
    QSettings().setValue(u"recovery/autosaveDelayMs"_s, 5 * 60 * 1000);
    QCOMPARE(Preferences::load().autosaveDelayMs, 5 * 60 * 1000);
    auto window = std::make_unique<MainWindow>();
    auto *autosaver = window->findChild<Autosaver *>();
    QVERIFY(autosaver);
    QVERIFY(!autosaver->isEnabled()); // the headless screenshot's window autosaves nothing
    auto *timer = autosaver->findChild<QTimer *>(u"autosaveTimer"_s);
    QVERIFY(timer);
    QCOMPARE(timer->interval(), 5 * 60 * 1000);
    // The dialog shows and gives whole seconds.
    PreferencesDialog dialog(Preferences::load());
    QCOMPARE(dialog.preferences().autosaveDelayMs, 5 * 60 * 1000);
}

int main(int argc, char *argv[])
{
    QApplication application(argc, argv);
    if (argc == 3 && std::strcmp(argv[1], "--editing-child") == 0)
        return editingChild(QString::fromLocal8Bit(argv[2]));
    setNames();
    TestAutosave test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_autosave.moc"
