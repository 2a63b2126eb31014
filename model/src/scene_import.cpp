#include "scene_import.h"

#include "input_file.h"
#include "model/scene_link.h"

#include <QCoreApplication>
#include <QFile>

#include <assimp/DefaultIOSystem.h>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cstring>

namespace bs::detail {

namespace {

//! Assimp's file access, refusing what a scene must not make it open: anything but a regular
//! file (a FIFO would block, /dev/zero never ends), a file beyond kMaxSceneBytes (checkInputFile),
//! any mode but reading. The first refusal is kept for the message.
class BoundedIOSystem : public Assimp::DefaultIOSystem
{
public:
    using Assimp::DefaultIOSystem::Exists;
    using Assimp::DefaultIOSystem::Open;

    bool Exists(const char *file) const override { return refusal(file).isEmpty(); }

    Assimp::IOStream *Open(const char *file, const char *mode) override
    {
        if (std::strchr(mode, 'w') || std::strchr(mode, 'a') || std::strchr(mode, '+'))
            return nullptr;
        const QString why = refusal(file);
        if (!why.isEmpty()) {
            if (m_refused.isEmpty())
                m_refused = why;
            return nullptr;
        }
        return DefaultIOSystem::Open(file, mode);
    }

    const QString &refused() const { return m_refused; }

private:
    static QString refusal(const char *file)
    {
        QString why;
        checkInputFile(QFile::decodeName(file), kMaxSceneBytes, &why);
        return why;
    }

    QString m_refused;
};

} // namespace

const aiScene *importScene(Assimp::Importer &importer, const QString &path, unsigned flags,
                           QString *reason)
{
    auto *io = new BoundedIOSystem; // the importer owns and deletes it
    importer.SetIOHandler(io);
    const aiScene *scene = importer.ReadFile(QFile::encodeName(path).toStdString(),
                                             flags | aiProcess_ValidateDataStructure);
    if (scene && scene->mRootNode)
        return scene;
    if (reason) {
        // The file refused explains Assimp's "unable to open file" better than Assimp can.
        *reason = !io->refused().isEmpty()
                      ? io->refused()
                      : QString::fromUtf8(importer.GetErrorString()).simplified();
    }
    return nullptr;
}

} // namespace bs::detail
