// The one way the model has Assimp read a file from outside (internal): the scene link, the 3D
// view's mesh and the verifier of exported glTF. Assimp opens the files a scene names itself (a
// glTF's buffers and images, an OBJ's materials): through this importer it opens only regular
// files within kMaxSceneBytes (model/scene_link.h) each, never writes, and the scene it returns has
// passed Assimp's own validation (every index inside its array), so that a hostile file is an error
// message, not a read of /dev/zero, an allocation of what a header claims or an index out of
// bounds.
#pragma once

#include <QString>

#include <QtGlobal>

struct aiScene;
namespace Assimp {
class Importer;
}

namespace bs::detail {

//! Reads `path` with `importer` (its IO handler replaced by the bounded one), with the
//! post-processing `flags` and aiProcess_ValidateDataStructure. Returns the scene, owned by
//! `importer`, or nullptr with `reason` set to why (Assimp's words, or the file refused).
const aiScene *importScene(Assimp::Importer &importer, const QString &path, unsigned flags,
                           QString *reason);

} // namespace bs::detail
