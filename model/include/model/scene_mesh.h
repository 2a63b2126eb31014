// The mesh of a scene's platform node, for the 3D view: read with Assimp (as the scene link and
// the glTF export read it), the node and its children flattened into one triangle list in the
// platform frame, so that what the view shows is what the export moves.
#pragma once

#include <QString>
#include <QVector3D>

#include <optional>
#include <vector>

namespace bs {

//! Triangles with one colour per vertex, in the platform frame (x, y, z up) [mm], relative to
//! the platform node's origin, which the export puts at the platform origin (P0 + T).
struct SceneMesh
{
    std::vector<QVector3D> positions; //!< [mm]
    std::vector<QVector3D> normals;   //!< unit, one per position
    std::vector<QVector3D> colours;   //!< the material's base colour, r g b in 0..1, per position
    std::vector<quint32> indices;     //!< three per triangle

    bool empty() const { return indices.empty(); }
};

//! The meshes of node `platformNode` of the scene at `path` and of its children, in the node's
//! own frame (its rotation and scale kept, its translation and its parents' transforms dropped:
//! the export animates the node about its rest position), converted from glTF's frame (x, y up,
//! z, metres) to the platform frame (x, y, z up, mm): the inverse of the export's (x, y, z) ->
//! (x, z, -y) / 1000. nullopt with `error` naming the file and the reason when the file cannot
//! be read or has no such node. A node without meshes gives an empty mesh.
std::optional<SceneMesh> loadSceneMesh(const QString &path, const QString &platformNode,
                                       QString *error);

} // namespace bs
