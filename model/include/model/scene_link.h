// The VR scene a project is tied to, read with Assimp: its nodes, its SHA-256, and whether a
// project's scene link still matches the file on disk.
#pragma once

#include "model/project.h"

#include <QString>
#include <QStringList>

#include <optional>

namespace bs {

//! What Balance Studio needs to know about a scene file.
struct SceneInfo
{
    QString path;          //!< the file as opened (absolute)
    QString sha256;        //!< lower-case hex SHA-256 of the file's bytes
    QStringList nodeNames; //!< every node, depth first from the root, the root first
};

//! The largest scene file read (docs/project-format.md, "scene") [bytes].
inline constexpr qint64 kMaxSceneBytes = 256LL * 1024 * 1024;

//! Lower-case hex SHA-256 of a scene file (a regular file of at most kMaxSceneBytes), or nullopt
//! with `error` naming the path and the reason.
std::optional<QString> fileSha256(const QString &path, QString *error);

//! The file name patterns of every format this build of Assimp reads ("*.gltf", "*.glb", ...).
QStringList sceneFilePatterns();

//! Loads a scene (glTF/GLB, FBX, OBJ: whatever Assimp reads) and lists its nodes. A file Assimp
//! cannot read is an error "<path>: cannot read the scene: <Assimp's reason>", never a crash.
std::optional<SceneInfo> loadSceneInfo(const QString &path, QString *error);

//! The scene file of a link, resolved against the folder of `projectPath` when relative.
QString resolveScenePath(const SceneLink &link, const QString &projectPath);

//! Checks a project's scene link against the file: the file exists and Assimp reads it, its
//! SHA-256 is the recorded one (when one is recorded), the platform node and every cue's node
//! exist. Returns the scene, or nullopt with one line naming the project, the field and the
//! value: "<project>: scene.platform_node: the scene has no node named "X"".
std::optional<SceneInfo> checkSceneLink(const SceneLink &link, const QString &projectPath,
                                        QString *error);

//! For opening a project: empty when it has no scene or the scene matches, else the problem
//! (missing, changed, unreadable, unknown node) as one warning line; planning goes on.
QString sceneLinkWarning(const Project &project, const QString &projectPath);

} // namespace bs
