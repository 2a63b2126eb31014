#include "model/scene_mesh.h"

#include "input_file.h"
#include "model/scene_link.h"
#include "scene_import.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>

#include <assimp/Importer.hpp>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <exception>

namespace bs {

namespace {

//! glTF (x, y up, z) in metres to the platform frame (x, y, z up) in mm: the inverse of
//! gltf_export.cpp's platformToScene(), (x, y, z) -> (x, z, -y).
QVector3D sceneToPlatform(const aiVector3D &v, float scale)
{
    return QVector3D(v.x, -v.z, v.y) * scale;
}

QVector3D baseColour(const aiMaterial *material)
{
    aiColor4D colour(0.8f, 0.8f, 0.8f, 1.0f);
    if (material && material->Get(AI_MATKEY_BASE_COLOR, colour) != AI_SUCCESS)
        material->Get(AI_MATKEY_COLOR_DIFFUSE, colour);
    return QVector3D(colour.r, colour.g, colour.b);
}

//! The most vertices the 3D view takes from a platform node and its children: a node may use a
//! mesh many times, so a small file can ask for any number (36 bytes each, plus the indices).
constexpr std::size_t kSceneMeshMaxVertices = 4'000'000;

//! False when the meshes would pass kSceneMeshMaxVertices.
bool appendNode(const aiScene &scene, const aiNode &node, const aiMatrix4x4 &transform,
                SceneMesh &mesh)
{
    aiMatrix3x3 normalMatrix(transform);
    normalMatrix.Inverse().Transpose();
    for (unsigned int m = 0; m < node.mNumMeshes; ++m) {
        const aiMesh *part =
            node.mMeshes[m] < scene.mNumMeshes ? scene.mMeshes[node.mMeshes[m]] : nullptr;
        if (!part || !part->HasFaces() || !part->mVertices)
            continue;
        if (mesh.positions.size() + part->mNumVertices > kSceneMeshMaxVertices)
            return false;
        const auto first = static_cast<quint32>(mesh.positions.size());
        const QVector3D colour = baseColour(part->mMaterialIndex < scene.mNumMaterials
                                                ? scene.mMaterials[part->mMaterialIndex]
                                                : nullptr);
        for (unsigned int v = 0; v < part->mNumVertices; ++v) {
            mesh.positions.push_back(sceneToPlatform(transform * part->mVertices[v], 1000.0f));
            const aiVector3D n = part->mNormals ? (normalMatrix * part->mNormals[v]).Normalize()
                                                : aiVector3D(0, 1, 0);
            mesh.normals.push_back(sceneToPlatform(n, 1.0f));
            mesh.colours.push_back(colour);
        }
        for (unsigned int f = 0; f < part->mNumFaces; ++f) {
            const aiFace &face = part->mFaces[f];
            if (face.mNumIndices != 3)
                continue; // points and lines left by the triangulation
            for (unsigned int k = 0; k < 3; ++k)
                mesh.indices.push_back(first + face.mIndices[k]);
        }
    }
    for (unsigned int c = 0; c < node.mNumChildren; ++c) {
        if (!appendNode(scene, *node.mChildren[c], transform * node.mChildren[c]->mTransformation,
                        mesh))
            return false;
    }
    return true;
}

} // namespace

std::optional<SceneMesh> loadSceneMesh(const QString &path, const QString &platformNode,
                                       QString *error)
{
    const auto fail = [&](const QString &reason) -> std::optional<SceneMesh> {
        if (error)
            *error = QCoreApplication::translate("bs::Scene", "%1: cannot read the scene: %2")
                         .arg(path, reason);
        return std::nullopt;
    };
    if (QString refused; !detail::checkInputFile(path, kMaxSceneBytes, &refused)) {
        if (error)
            *error = refused;
        return std::nullopt;
    }
    try {
        Assimp::Importer importer;
        QString reason;
        const aiScene *scene = detail::importScene(
            importer, path, aiProcess_Triangulate | aiProcess_GenNormals | aiProcess_SortByPType,
            &reason);
        if (!scene)
            return fail(reason);
        const QByteArray name = platformNode.toUtf8();
        const aiNode *node = scene->mRootNode->FindNode(name.constData());
        if (!node) {
            return fail(QCoreApplication::translate("bs::Scene", "the scene has no node named %1")
                            .arg(QLatin1Char('"') + platformNode + QLatin1Char('"')));
        }
        // The node's rotation and scale, about its own origin (the platform origin).
        aiMatrix4x4 rest = node->mTransformation;
        rest.a4 = rest.b4 = rest.c4 = 0;
        SceneMesh mesh;
        if (!appendNode(*scene, *node, rest, mesh)) {
            return fail(QCoreApplication::translate(
                            "bs::Scene", "the node %1 and its children have more than %2 vertices")
                            .arg(QLatin1Char('"') + platformNode + QLatin1Char('"'))
                            .arg(kSceneMeshMaxVertices));
        }
        return mesh;
    } catch (const std::exception &e) {
        return fail(QString::fromUtf8(e.what()));
    } catch (...) {
        return fail(QStringLiteral("unknown error"));
    }
}

} // namespace bs
