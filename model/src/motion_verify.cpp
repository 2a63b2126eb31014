// Verification of motion files, deliberately independent of motion_file.cpp and of the planner:
// the format is detected from the contents, then each format's verifier (motion_verify_json.cpp,
// motion_verify_csv.cpp, motion_verify_gltf.cpp) parses the file itself and runs the checks all
// formats share (motion_verify_samples.cpp).
#include "model/motion_verify.h"

#include "input_file.h"
#include "motion_verify_samples.h"

#include <exception>

namespace bs {

namespace {

constexpr qint64 kMaxMotionBytes = qint64(1) << 30; //!< docs/motion-format.md

MotionCheck detectAndVerify(const QString &path)
{
    using namespace verify;
    SampleVerifier unknown(path);
    detail::InputFile file;
    QString refused;
    if (!detail::openInputFile(file, path, kMaxMotionBytes, &refused)) {
        MotionCheck check;
        check.message = refused;
        return check;
    }
    // The kind of file from its first bytes; each verifier reads the file in pieces.
    const QByteArray head = file.peek(4096);
    if (file.error() != QFileDevice::NoError)
        return unknown.fail(
            MotionVerifyText::tr("cannot read the file: %1").arg(file.errorString()));
    if (head.startsWith("# format: "))
        return verifyMotionCsv(path, file);
    if (head.trimmed().startsWith('{'))
        return verifyMotionJson(path, file);
    if (head.startsWith("glTF"))
        return verifyMotionGltf(path);
    return unknown.fail(
        MotionVerifyText::tr("not a Balance Studio motion file (expected a %1 JSON file, a %2 file "
                             "or an exported glTF)")
            .arg(QLatin1String(kFormat), QLatin1String(kCsvFormat)));
}

} // namespace

MotionCheck verifyMotionFile(const QString &path)
{
    try {
        return detectAndVerify(path);
    } catch (const std::exception &e) {
        MotionCheck check;
        check.message = QCoreApplication::translate("bs::MotionVerify", "%1: %2")
                            .arg(path, QString::fromUtf8(e.what()));
        return check;
    }
}

} // namespace bs
