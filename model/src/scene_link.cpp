#include "model/scene_link.h"

#include "input_file.h"
#include "scene_import.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include <exception>
#include <string>

namespace bs {

namespace {

void collectNodes(const aiNode *node, QStringList &names)
{
    if (!node)
        return;
    names.append(QString::fromUtf8(node->mName.C_Str()));
    for (unsigned int i = 0; i < node->mNumChildren; ++i)
        collectNodes(node->mChildren[i], names);
}

QString quoted(const QString &text)
{
    return QLatin1Char('"') + text + QLatin1Char('"');
}

} // namespace

std::optional<QString> fileSha256(const QString &path, QString *error)
{
    detail::InputFile file;
    if (!detail::openInputFile(file, path, kMaxSceneBytes, error))
        return std::nullopt;
    QCryptographicHash hash(QCryptographicHash::Sha256);
    if (!hash.addData(&file)) {
        if (error) {
            *error = QCoreApplication::translate("bs::Scene", "%1: cannot read the file: %2")
                         .arg(path, file.errorString());
        }
        return std::nullopt;
    }
    return QString::fromLatin1(hash.result().toHex());
}

QStringList sceneFilePatterns()
{
    std::string list;
    Assimp::Importer().GetExtensionList(list); // "*.3ds;*.obj;..."
    QStringList patterns;
    const QStringList parts =
        QString::fromStdString(list).split(QLatin1Char(';'), Qt::SkipEmptyParts);
    for (const QString &part : parts)
        patterns.append(part.trimmed().toLower());
    patterns.removeAll(QString());
    patterns.removeDuplicates();
    return patterns;
}

std::optional<SceneInfo> loadSceneInfo(const QString &path, QString *error)
{
    const QFileInfo info(path);
    if (!info.exists()) {
        if (error) {
            *error = QCoreApplication::translate("bs::Scene", "%1: the scene file does not exist")
                         .arg(path);
        }
        return std::nullopt;
    }
    SceneInfo scene;
    scene.path = info.absoluteFilePath();
    const auto hash = fileSha256(scene.path, error);
    if (!hash)
        return std::nullopt;
    scene.sha256 = *hash;

    QString reason;
    try {
        Assimp::Importer importer;
        // No post-processing: only the node hierarchy is needed, and it must stay as written.
        if (const aiScene *imported = detail::importScene(importer, scene.path, 0, &reason))
            collectNodes(imported->mRootNode, scene.nodeNames);
    } catch (const std::exception &e) {
        reason = QString::fromUtf8(e.what());
    } catch (...) {
        reason = QStringLiteral("unknown error");
    }
    if (scene.nodeNames.isEmpty()) {
        if (error) {
            *error = QCoreApplication::translate("bs::Scene", "%1: cannot read the scene: %2")
                         .arg(path, reason.simplified().isEmpty()
                                        ? QCoreApplication::translate("bs::Scene", "no nodes found")
                                        : reason.simplified());
        }
        return std::nullopt;
    }
    return scene;
}

QString resolveScenePath(const SceneLink &link, const QString &projectPath)
{
    if (QDir::isAbsolutePath(link.file))
        return QDir::cleanPath(link.file);
    return QDir::cleanPath(QFileInfo(projectPath).absoluteDir().filePath(link.file));
}

std::optional<SceneInfo> checkSceneLink(const SceneLink &link, const QString &projectPath,
                                        QString *error)
{
    auto failed = [&](const QString &field, const QString &what) -> std::optional<SceneInfo> {
        if (error) {
            *error = QCoreApplication::translate("bs::Scene", "%1: %2: %3")
                         .arg(projectPath, field, what);
        }
        return std::nullopt;
    };
    const QString path = resolveScenePath(link, projectPath);
    // A folder or a device is not missing: loadSceneInfo's opener says what it is.
    if (!QFileInfo::exists(path)) {
        return failed(QStringLiteral("scene.file"),
                      QCoreApplication::translate(
                          "bs::Scene", "the scene file %1 does not exist (looked for %2)")
                          .arg(quoted(link.file), path));
    }
    QString reason;
    const auto scene = loadSceneInfo(path, &reason);
    if (!scene)
        return failed(QStringLiteral("scene.file"), reason);
    if (!link.sha256.isEmpty() && link.sha256 != scene->sha256) {
        return failed(QStringLiteral("scene.sha256"),
                      QCoreApplication::translate(
                          "bs::Scene",
                          "the scene file %1 has changed since it was linked (SHA-256 now %2, "
                          "linked %3)")
                          .arg(quoted(link.file), scene->sha256, link.sha256));
    }
    if (!scene->nodeNames.contains(link.platformNode)) {
        return failed(QStringLiteral("scene.platform_node"),
                      QCoreApplication::translate("bs::Scene", "the scene has no node named %1")
                          .arg(quoted(link.platformNode)));
    }
    for (std::size_t i = 0; i < link.cues.size(); ++i) {
        const SceneCue &cue = link.cues[i];
        if (!cue.node.isEmpty() && !scene->nodeNames.contains(cue.node)) {
            return failed(
                QCoreApplication::translate("bs::Scene", "scene.cues, cue %1, node").arg(i + 1),
                QCoreApplication::translate("bs::Scene", "the scene has no node named %1")
                    .arg(quoted(cue.node)));
        }
    }
    return scene;
}

QString sceneLinkWarning(const Project &project, const QString &projectPath)
{
    if (!project.scene)
        return {};
    QString problem;
    if (checkSceneLink(*project.scene, projectPath, &problem))
        return {};
    return problem;
}

} // namespace bs
