#include "model/gltf_export.h"

#include "input_file.h"
#include "model/scene_link.h"

#include "planner/forward_kinematics.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <exception>
#include <memory>
#include <string_view>

namespace bs {

namespace {

//! Translation context of this file's messages (lupdate reads Q_DECLARE_TR_FUNCTIONS).
struct GltfText
{
    Q_DECLARE_TR_FUNCTIONS(bs::Gltf)
};

//! Platform base frame (z up) to glTF (y up): (x, y, z) -> (x, z, -y).
Eigen::Matrix3d platformToScene()
{
    Eigen::Matrix3d c;
    c << 1, 0, 0, 0, 0, 1, 0, -1, 0;
    return c;
}

//! Text glTF from Assimp's "gltf2" blobs: Assimp names the buffer files "$blobfile.<name>" in
//! the JSON and hands them over as further blobs; each is embedded as a data URI so that the
//! .gltf is one self-contained file. Empty, with `error` set, when a blob is not a buffer of it.
QByteArray embedBuffers(const aiExportDataBlob &blob, QString *error)
{
    QJsonParseError parse;
    QJsonDocument doc = QJsonDocument::fromJson(
        QByteArray(static_cast<const char *>(blob.data), qsizetype(blob.size)), &parse);
    if (parse.error != QJsonParseError::NoError || !doc.isObject()) {
        *error = GltfText::tr("Assimp wrote a glTF that is not JSON: %1").arg(parse.errorString());
        return {};
    }
    QJsonObject root = doc.object();
    QJsonArray buffers = root.value(QLatin1String("buffers")).toArray();
    for (const aiExportDataBlob *extra = blob.next; extra; extra = extra->next) {
        const QString uri = QStringLiteral("$blobfile.") + QString::fromUtf8(extra->name.C_Str());
        bool found = false;
        for (qsizetype i = 0; i < buffers.size(); ++i) {
            QJsonObject buffer = buffers[i].toObject();
            if (buffer.value(QLatin1String("uri")).toString() != uri)
                continue;
            const QByteArray bytes(static_cast<const char *>(extra->data), qsizetype(extra->size));
            buffer.insert(
                QLatin1String("uri"),
                QString::fromLatin1("data:application/octet-stream;base64," + bytes.toBase64()));
            buffers[i] = buffer;
            found = true;
        }
        if (!found) {
            *error = GltfText::tr("Assimp wrote a file \"%1\" that is not a buffer of the glTF")
                         .arg(QString::fromUtf8(extra->name.C_Str()));
            return {};
        }
    }
    root.insert(QLatin1String("buffers"), buffers);
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

bool cancelled(const std::atomic<bool> *cancel)
{
    return cancel && cancel->load(std::memory_order_relaxed);
}

} // namespace

std::optional<std::vector<planner::Pose>> platformPoses(const Motion &motion, QString *error,
                                                        const std::atomic<bool> *cancel)
{
    const MotionSamples samples = motion.samples();
    std::vector<planner::CylinderValues> lengths;
    lengths.reserve(samples.size());
    for (std::size_t k = 0; k < samples.size(); ++k)
        lengths.push_back(samples[k].position);
    std::size_t failedAt = 0;
    auto poses = planner::followPoses(motion.platform.geometry, lengths, motion.startPose,
                                      &failedAt, cancel);
    if (!poses && error) {
        if (cancelled(cancel))
            *error = GltfText::tr("cancelled");
        else
            *error =
                GltfText::tr("forward kinematics: no platform pose found for the lengths at t = "
                             "%1 s")
                    .arg(samples.time(failedAt));
    }
    return poses;
}

bool exportGltf(const Motion &motion, const QString &path, QString *error,
                const std::atomic<bool> *cancel)
{
    auto failed = [&](const QString &what) {
        if (error)
            *error = GltfText::tr("%1: %2").arg(path, what);
        return false;
    };
    const QString suffix = QFileInfo(path).suffix().toLower();
    const bool binary = suffix == QLatin1String("glb");
    if (!binary && suffix != QLatin1String("gltf"))
        return failed(GltfText::tr("a glTF file name must end in .glb (binary) or .gltf (text)"));
    if (!motion.scene)
        return failed(
            GltfText::tr("a glTF export needs a scene, and the motion has none: link one in the "
                         "project"));
    const MotionScene &link = *motion.scene;
    QString problem;
    const auto poses = platformPoses(motion, &problem, cancel);
    if (!poses)
        return failed(problem);

    if (!detail::checkInputFile(link.path, kMaxSceneBytes, &problem))
        return failed(problem);
    QByteArray bytes;
    try {
        Assimp::Importer importer;
        if (!importer.ReadFile(QFile::encodeName(link.path).toStdString(), 0))
            return failed(GltfText::tr("cannot read the scene %1: %2")
                              .arg(link.path, QString::fromUtf8(importer.GetErrorString())));
        // The scene is ours from here on; `delete` frees it and everything it owns.
        std::unique_ptr<aiScene> scene(importer.GetOrphanedScene());
        if (!scene || !scene->mRootNode)
            return failed(GltfText::tr("the scene %1 has no nodes").arg(link.path));
        if (scene->mNumMeshes == 0)
            return failed(GltfText::tr("the scene %1 has no meshes to export").arg(link.path));
        const QByteArray nodeName = link.platformNode.toUtf8();
        aiNode *node = scene->mRootNode->FindNode(nodeName.constData());
        if (!node)
            return failed(
                GltfText::tr("the scene has no node named \"%1\"").arg(link.platformNode));
        if (node == scene->mRootNode)
            return failed(
                GltfText::tr("the platform node \"%1\" is the scene's root; pick a node below it")
                    .arg(link.platformNode));

        aiVector3D restScale, restPosition;
        aiQuaternion restRotation;
        node->mTransformation.Decompose(restScale, restRotation, restPosition);
        const Eigen::Quaterniond rest(restRotation.w, restRotation.x, restRotation.y,
                                      restRotation.z);
        const Eigen::Matrix3d c = platformToScene();

        constexpr double kTicksPerSecond = 1000.0; // key times in ms, as Assimp's glTF reader
        const MotionSamples samples = motion.samples();
        const auto count = static_cast<unsigned int>(samples.size());
        auto channel = std::make_unique<aiNodeAnim>();
        channel->mNodeName = aiString(nodeName.constData());
        const aiString channelNodeName = channel->mNodeName;
        channel->mNumPositionKeys = channel->mNumRotationKeys = channel->mNumScalingKeys = count;
        channel->mPositionKeys = new aiVectorKey[count];
        channel->mRotationKeys = new aiQuatKey[count];
        channel->mScalingKeys = new aiVectorKey[count];
        for (unsigned int k = 0; k < count; ++k) {
            const planner::Pose &p = (*poses)[k];
            const double time = samples.time(k) * kTicksPerSecond;
            const Eigen::Vector3d offset = c * Eigen::Vector3d(p.x, p.y, p.z) / 1000.0; // mm -> m
            const Eigen::Quaterniond q(Eigen::Matrix3d(c * planner::rotation(p) * c.transpose()));
            const Eigen::Quaterniond r = (q * rest).normalized();
            channel->mPositionKeys[k] =
                aiVectorKey(time, aiVector3D(restPosition.x + ai_real(offset.x()),
                                             restPosition.y + ai_real(offset.y()),
                                             restPosition.z + ai_real(offset.z())));
            channel->mRotationKeys[k] = aiQuatKey(
                time, aiQuaternion(ai_real(r.w()), ai_real(r.x()), ai_real(r.y()), ai_real(r.z())));
            channel->mScalingKeys[k] = aiVectorKey(time, restScale);
        }
        auto animation = std::make_unique<aiAnimation>();
        animation->mName = aiString(kPlatformAnimationName);
        animation->mTicksPerSecond = kTicksPerSecond;
        animation->mDuration = motion.totalTime * kTicksPerSecond;
        animation->mNumChannels = 1;
        animation->mChannels = new aiNodeAnim *[1] { channel.release() };

        // The scene's own animations stay; one of ours (the scene is itself an export) is
        // replaced. Another animation moving the platform node would fight the platform's.
        std::vector<aiAnimation *> animations;
        for (unsigned int i = 0; i < scene->mNumAnimations; ++i) {
            aiAnimation *other = scene->mAnimations[i];
            scene->mAnimations[i] = nullptr;
            if (std::string_view(other->mName.C_Str()) == kPlatformAnimationName) {
                delete other;
                continue;
            }
            animations.push_back(other);
        }
        delete[] scene->mAnimations;
        scene->mAnimations = nullptr;
        scene->mNumAnimations = 0;
        animations.push_back(animation.release());
        // aiScene's destructor frees the array and each entry.
        scene->mAnimations = new aiAnimation *[animations.size()];
        std::copy(animations.begin(), animations.end(), scene->mAnimations);
        scene->mNumAnimations = static_cast<unsigned int>(animations.size());
        for (std::size_t i = 0; i + 1 < animations.size(); ++i) {
            const aiAnimation *other = animations[i];
            for (unsigned int ch = 0; ch < other->mNumChannels; ++ch) {
                if (other->mChannels[ch]->mNodeName == channelNodeName)
                    return failed(
                        GltfText::tr("the scene's animation \"%1\" already moves the "
                                     "platform node \"%2\"; only the platform may move it")
                            .arg(QString::fromUtf8(other->mName.C_Str()), link.platformNode));
            }
        }
        if (cancelled(cancel))
            return failed(GltfText::tr("cancelled"));

        Assimp::Exporter exporter;
        const aiExportDataBlob *blob =
            exporter.ExportToBlob(scene.get(), binary ? "glb2" : "gltf2");
        if (!blob || !blob->data || blob->size == 0) {
            const QString reason = QString::fromUtf8(exporter.GetErrorString()).simplified();
            return failed(
                GltfText::tr("Assimp cannot write the glTF: %1")
                    .arg(reason.isEmpty() ? GltfText::tr("Assimp gives no reason") : reason));
        }
        if (binary) {
            if (blob->next)
                return failed(GltfText::tr("Assimp wrote more than one file for a GLB"));
            bytes = QByteArray(static_cast<const char *>(blob->data), qsizetype(blob->size));
        } else {
            bytes = embedBuffers(*blob, &problem);
            if (bytes.isEmpty())
                return failed(problem);
        }
    } catch (const std::exception &e) {
        return failed(GltfText::tr("Assimp failed: %1").arg(QString::fromUtf8(e.what())));
    } catch (...) {
        return failed(GltfText::tr("Assimp failed"));
    }
    if (cancelled(cancel))
        return failed(GltfText::tr("cancelled"));
    return writeFileAtomically(path, bytes, error);
}

} // namespace bs
