// Verification of an exported glTF or GLB, read with Assimp.
#include "model/cell_value.h"
#include "motion_verify_samples.h"
#include "scene_import.h"

#include "model/gltf_export.h"

#include <QFile>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include <cmath>
#include <exception>
#include <string_view>

namespace bs::verify {

namespace {

class GltfVerifier : public SampleVerifier
{
public:
    using SampleVerifier::SampleVerifier;

    //! What can be checked without the platform: Assimp reads it; the animation named
    //! kPlatformAnimationName (the scene may have others) has one channel on a node that exists
    //! and that no other animation moves; translation, rotation and scale keys agree in number
    //! and time; times follow the sample rule at the rate of the first step, to the duration;
    //! rotations are unit quaternions.
    MotionCheck run()
    {
        m_check.kind = QStringLiteral("gltf");
        try {
            Assimp::Importer importer;
            QString reason;
            const aiScene *scene = detail::importScene(importer, m_path, 0, &reason);
            if (!scene)
                return fail(MotionVerifyText::tr("cannot read the glTF: %1").arg(reason));
            // The platform's animation, found by its name among the scene's own.
            const aiAnimation *animation = nullptr;
            for (unsigned i = 0; i < scene->mNumAnimations; ++i) {
                if (std::string_view(scene->mAnimations[i]->mName.C_Str()) !=
                    kPlatformAnimationName)
                    continue;
                if (animation)
                    return fail(MotionVerifyText::tr("the glTF has two animations named \"%1\"")
                                    .arg(QLatin1String(kPlatformAnimationName)));
                animation = scene->mAnimations[i];
            }
            if (!animation)
                return fail(MotionVerifyText::tr("the glTF has no animation named \"%1\" (it has "
                                                 "%n other animation(s))",
                                                 nullptr, int(scene->mNumAnimations))
                                .arg(QLatin1String(kPlatformAnimationName)));
            if (animation->mNumChannels != 1)
                return fail(MotionVerifyText::tr("the animation \"%1\" must move one node, it "
                                                 "moves %n",
                                                 nullptr, int(animation->mNumChannels))
                                .arg(QLatin1String(kPlatformAnimationName)));
            const aiNodeAnim *channel = animation->mChannels[0];
            if (!scene->mRootNode->FindNode(channel->mNodeName))
                return fail(MotionVerifyText::tr(
                                "the animation moves a node the scene does not have: \"%1\"")
                                .arg(QString::fromUtf8(channel->mNodeName.C_Str())));
            // ... and the platform node moves with the platform alone.
            for (unsigned i = 0; i < scene->mNumAnimations; ++i) {
                const aiAnimation *other = scene->mAnimations[i];
                for (unsigned c = 0; other != animation && c < other->mNumChannels; ++c) {
                    if (other->mChannels[c]->mNodeName == channel->mNodeName)
                        return fail(MotionVerifyText::tr(
                                        "the animation \"%1\" also moves the platform node "
                                        "\"%2\"")
                                        .arg(QString::fromUtf8(other->mName.C_Str()),
                                             QString::fromUtf8(channel->mNodeName.C_Str())));
                }
            }
            const unsigned count = channel->mNumPositionKeys;
            if (count < 2 || channel->mNumRotationKeys != count ||
                (channel->mNumScalingKeys != 0 && channel->mNumScalingKeys != count))
                return fail(MotionVerifyText::tr(
                                "the animation's translation, rotation and scale keys differ in "
                                "number (%1, %2, %3)")
                                .arg(channel->mNumPositionKeys)
                                .arg(channel->mNumRotationKeys)
                                .arg(channel->mNumScalingKeys));
            const double ticks =
                animation->mTicksPerSecond > 0.0 ? animation->mTicksPerSecond : 1.0;
            const double period =
                (channel->mPositionKeys[1].mTime - channel->mPositionKeys[0].mTime) / ticks;
            if (!(period > 0.0))
                return violated(MotionVerifyText::tr("animation, key 2"), period, 0,
                                QStringLiteral("time"),
                                MotionVerifyText::tr("is not after the first key:"), period, 0.0,
                                QStringLiteral("s"));
            m_total = channel->mPositionKeys[count - 1].mTime / ticks;
            m_rate = 1.0 / period;
            // The rate and the length every motion file keeps (key times are 32-bit floats: a
            // 10 Hz period reads as 0.100000001 s, hence the 1e-6 allowance).
            if (!(m_rate >= kMinSampleRateHz * (1.0 - 1e-6) &&
                  m_rate <= kMaxSampleRateHz * (1.0 + 1e-6)))
                return violated(MotionVerifyText::tr("animation, key 2"), period, 0,
                                QStringLiteral("rate"),
                                MotionVerifyText::tr("gives a sample rate outside %1-%2 Hz:")
                                    .arg(kMinSampleRateHz)
                                    .arg(kMaxSampleRateHz),
                                m_rate, kMaxSampleRateHz, QStringLiteral("Hz"));
            if (!(m_total > 0.0 && m_total <= kMaxTotalTimeS))
                return violated(MotionVerifyText::tr("animation, last key"), m_total, 0,
                                QStringLiteral("time"),
                                MotionVerifyText::tr("is outside the (0, %1] s a motion may last:")
                                    .arg(kMaxTotalTimeS),
                                m_total, kMaxTotalTimeS, QStringLiteral("s"));
            m_check.samples = count;
            m_check.rateHz = m_rate;
            m_check.totalTime = m_total;
            // Key times are 32-bit floats in glTF: 1e-6 relative plus 1 microsecond.
            const double tol = 1e-6 + 1e-6 * m_total;
            // The key times only: a glTF carries no lengths and no limits.
            beginSamples(count, {tol, false, false, false});
            for (unsigned k = 0; k < count; ++k) {
                Sample s;
                s.time = channel->mPositionKeys[k].mTime / ticks;
                addSample(s);
            }
            endSamples();
            if (timeViolation())
                return *timeViolation();
            for (unsigned k = 0; k < count; ++k) {
                const double t = channel->mPositionKeys[k].mTime / ticks;
                const double r = channel->mRotationKeys[k].mTime / ticks;
                if (std::abs(r - t) > tol)
                    return violated(MotionVerifyText::tr("animation, key %1").arg(k + 1), r, 0,
                                    QStringLiteral("time"),
                                    MotionVerifyText::tr("of the rotation differs from the "
                                                         "translation's:"),
                                    r, t, QStringLiteral("s"));
                const aiQuaternion &q = channel->mRotationKeys[k].mValue;
                const double norm = std::sqrt(double(q.w) * q.w + double(q.x) * q.x +
                                              double(q.y) * q.y + double(q.z) * q.z);
                const aiVector3D &p = channel->mPositionKeys[k].mValue;
                if (std::abs(norm - 1.0) > 1e-4 || !std::isfinite(p.x) || !std::isfinite(p.y) ||
                    !std::isfinite(p.z))
                    return violated(MotionVerifyText::tr("animation, key %1").arg(k + 1), t, 0,
                                    QStringLiteral("rotation"),
                                    MotionVerifyText::tr("is not a unit quaternion:"), norm, 1.0,
                                    QString());
            }
            const double duration = animation->mDuration / ticks;
            if (std::abs(duration - m_total) > tol)
                return violated(QStringLiteral("animation"), m_total, 0, QStringLiteral("duration"),
                                MotionVerifyText::tr("differs from the last key:"), duration,
                                m_total, QStringLiteral("s"));
        } catch (const std::exception &e) {
            return fail(
                MotionVerifyText::tr("cannot read the glTF: %1").arg(QString::fromUtf8(e.what())));
        } catch (...) {
            return fail(MotionVerifyText::tr("cannot read the glTF"));
        }
        m_check.ok = true;
        return m_check;
    }
};

} // namespace

MotionCheck verifyMotionGltf(const QString &path)
{
    return GltfVerifier(path).run();
}

} // namespace bs::verify
