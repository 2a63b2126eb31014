// One libFuzzer target: the reader of fuzz_support.cpp named by BS_FUZZ_TARGET (set by
// tests/fuzz/CMakeLists.txt, one executable per reader). A reader that misbehaves aborts, so that
// libFuzzer keeps the input.
#include "fuzz_support.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace {

const bs::fuzz::Target &self()
{
    static const bs::fuzz::Target *const target = bs::fuzz::target(BS_FUZZ_TARGET);
    if (!target)
        std::abort();
    return *target;
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    bs::fuzz::initialise(argc, argv);
    self();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const QString problem =
        self().read(QByteArray(reinterpret_cast<const char *>(data), static_cast<qsizetype>(size)));
    if (!problem.isEmpty()) {
        std::fprintf(stderr, "%s: %s\n", BS_FUZZ_TARGET, qPrintable(problem));
        std::abort();
    }
    return 0;
}
