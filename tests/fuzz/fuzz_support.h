// The readers of outside data as the fuzz targets of tests/fuzz feed them (one function per
// target, the same for libFuzzer and for tst_fuzz_regressions, which replays the committed
// inputs in every build), and what the targets share: a fixed hash seed (the same input runs the
// same way every time) and one temporary file per name under a temporary folder made once per
// process, so that the readers that take a path read the input from a file and nothing is
// written anywhere else.
#pragma once

#include <QByteArray>
#include <QString>

#include <vector>

namespace bs::fuzz {

//! Feeds `input` to one reader. Returns "" when the reader behaved (it read the input, or
//! refused it with a message), else what went wrong (a refusal without a message, a result that
//! breaks the reader's own promise). A crash, a leak or a hang is the sanitizers' to report.
using Reader = QString (*)(const QByteArray &input);

struct Target
{
    const char *name; //!< the fuzz target, its folders in corpus/ and regressions/
    Reader read;
};

//! Every target, in the order of tests/fuzz/CMakeLists.txt.
const std::vector<Target> &targets();
//! The target called `name`; nullptr when there is none.
const Target *target(const char *name);

//! The fixed hash seed, the application object and the temporary folder; libFuzzer's
//! LLVMFuzzerInitialize calls it (a test has its own application and calls nothing).
void initialise(int *argc, char ***argv);

//! Writes `input` to the file `name` (e.g. "input.csv") of the process's temporary folder
//! (under /dev/shm when it exists, for speed), replacing what it held; returns its path. The same
//! name gives the same path every time.
QString writeInput(const QByteArray &input, const QString &name);

} // namespace bs::fuzz
