#include "fuzz_support.h"

#include "model/document.h"
#include "model/ground_motion.h"
#include "model/motion_verify.h"
#include "model/project.h"
#include "model/recording.h"
#include "model/scene_link.h"
#include "model/scene_mesh.h"
#include "model/vehicle_recording.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QHashFunctions>
#include <QTemporaryDir>

#include <cstdlib>
#include <cstring>

namespace bs::fuzz {

namespace {

QTemporaryDir &folder()
{
    // Removed with its files when the process exits normally; a crash leaves it for inspection.
    static QTemporaryDir dir(QDir(QStringLiteral("/dev/shm")).exists()
                                 ? QStringLiteral("/dev/shm/bs-fuzz-XXXXXX")
                                 : QDir::tempPath() + QStringLiteral("/bs-fuzz-XXXXXX"));
    if (!dir.isValid())
        std::abort(); // the harness, not a reader, failed
    return dir;
}

const QString kNoReason = QStringLiteral("refused without saying why");

//! The project reader, and what opening a project does with what it read: the conversion to
//! the planner's input. A project that reads saves as a file that reads again.
QString readProject(const QByteArray &input)
{
    const QString source = QStringLiteral("fuzz.bsproj");
    QString error;
    const auto project = parseProject(input, source, &error);
    if (!project)
        return error.isEmpty() ? kNoReason : QString();
    QString again;
    if (!parseProject(serializeProject(*project), source, &again))
        return QStringLiteral("a project that reads saves as one that does not: ") + again;
    QString planError;
    (void)toPlanInput(*project, source, &planError);
    return {};
}

//! The motion file verifier, which tells JSON, CSV, glTF and GLB apart by the first bytes. The
//! file is named for what its bytes look like, as a user's would be: Assimp picks its importer
//! from the name.
QString readMotionFile(const QByteArray &input)
{
    QString name = QStringLiteral("motion.json");
    if (input.startsWith("glTF"))
        name = QStringLiteral("motion.glb");
    else if (input.startsWith("# format: "))
        name = QStringLiteral("motion.csv");
    else if (input.contains("\"asset\""))
        name = QStringLiteral("motion.gltf");
    const MotionCheck check = verifyMotionFile(writeInput(input, name));
    return !check.ok && check.message.isEmpty() ? kNoReason : QString();
}

QString readRecording(const QByteArray &input)
{
    QString error;
    const auto recording =
        loadRecording(writeInput(input, QStringLiteral("recording.tsv")), &error);
    return !recording && error.isEmpty() ? kNoReason : QString();
}

QString readVehicleRecording(const QByteArray &input)
{
    QString error;
    const auto samples =
        loadVehicleRecording(writeInput(input, QStringLiteral("vehicle.csv")), &error);
    return !samples && error.isEmpty() ? kNoReason : QString();
}

//! PEER AT2 for bytes that name NPTS (the AT2 header's), CSV otherwise, in g for odd lengths.
QString readGroundMotion(const QByteArray &input)
{
    const bool at2 = input.contains("NPTS");
    const QString path =
        writeInput(input, at2 ? QStringLiteral("record.at2") : QStringLiteral("record.csv"));
    QString error;
    const auto record = loadGroundMotion(path, input.size() % 2 == 1, &error);
    return !record && error.isEmpty() ? kNoReason : QString();
}

//! Via points pasted (Document::pasteRows) and imported from a CSV file (Document::importCsv)
//! into a new document on the bundled preset, once in workspace and once in joint space.
QString readViaPoints(const QByteArray &input)
{
    static const std::optional<Project> preset =
        Document::newProject(QStringLiteral("g-balance"), nullptr);
    if (!preset)
        return QStringLiteral("the bundled preset does not load");
    const QString text = QString::fromUtf8(input);
    const QString path = writeInput(input, QStringLiteral("via_points.csv"));
    for (const ViaPointSpace space : {ViaPointSpace::Workspace, ViaPointSpace::Joint}) {
        Project project = *preset;
        project.space = space;
        Document document;
        document.reset(project);
        QString error;
        if (!document.pasteRows(1, text, &error) && error.isEmpty())
            return QStringLiteral("paste: ") + kNoReason;
        error.clear();
        if (!document.importCsv(path, &error) && error.isEmpty())
            return QStringLiteral("import: ") + kNoReason;
    }
    return {};
}

//! The scene link (loadSceneInfo: Assimp reads the file and its nodes are listed) and the 3D
//! view's mesh (loadSceneMesh) of the last node listed. Named as readMotionFile() names.
QString readScene(const QByteArray &input)
{
    QString name = QStringLiteral("scene.obj");
    if (input.startsWith("glTF"))
        name = QStringLiteral("scene.glb");
    else if (input.trimmed().startsWith('{'))
        name = QStringLiteral("scene.gltf");
    else if (input.startsWith("Kaydara FBX Binary") || input.startsWith("; FBX"))
        name = QStringLiteral("scene.fbx");
    const QString path = writeInput(input, name);
    QString error;
    const auto info = loadSceneInfo(path, &error);
    if (!info)
        return error.isEmpty() ? kNoReason : QString();
    error.clear();
    const auto mesh = loadSceneMesh(path, info->nodeNames.back(), &error);
    if (!mesh)
        return error.isEmpty() ? QStringLiteral("mesh: ") + kNoReason : QString();
    if (mesh->positions.size() != mesh->normals.size() ||
        mesh->positions.size() != mesh->colours.size() || mesh->indices.size() % 3 != 0)
        return QStringLiteral("the mesh's arrays disagree in size");
    for (const quint32 index : mesh->indices) {
        if (index >= mesh->positions.size())
            return QStringLiteral("a triangle names vertex %1 of %2")
                .arg(index)
                .arg(mesh->positions.size());
    }
    return {};
}

} // namespace

const std::vector<Target> &targets()
{
    static const std::vector<Target> all = {
        {"fuzz_project", readProject},
        {"fuzz_motion_file", readMotionFile},
        {"fuzz_recording", readRecording},
        {"fuzz_vehicle_recording", readVehicleRecording},
        {"fuzz_ground_motion", readGroundMotion},
        {"fuzz_via_points", readViaPoints},
        {"fuzz_scene", readScene},
    };
    return all;
}

const Target *target(const char *name)
{
    for (const Target &t : targets())
        if (std::strcmp(t.name, name) == 0)
            return &t;
    return nullptr;
}

void initialise(int *argc, char ***argv)
{
    // Before any QHash is made: the same input visits the same code every run.
    QHashSeed::setDeterministicGlobalSeed();
    static QCoreApplication app(*argc, *argv);
    folder();
}

QString writeInput(const QByteArray &input, const QString &name)
{
    const QString path = folder().filePath(name);
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate) || file.write(input) != input.size())
        std::abort(); // the harness, not a reader, failed
    return path;
}

} // namespace bs::fuzz
