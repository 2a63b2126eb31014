// Reading a JSON motion file without holding its samples (issue 12), for motion_verify_json.cpp.
// The file is read twice, in pieces: first to find samples.data and keep everything else (small:
// the header, the knots, the pieces), which Qt's parser then reads; then samples.data alone,
// strictly by the JSON grammar (RFC 8259), one row at a time. Private to the model library.
#pragma once

#include <QByteArray>
#include <QIODevice>
#include <QJsonParseError>

#include <array>
#include <functional>
#include <string>

namespace bs::verify {

//! Where a motion file's samples are, found without reading them.
struct JsonSamplesLocation
{
    //! The document with the elements of the root's samples.data left out (its "[]" kept).
    QByteArray skeleton;
    qint64 dataStart = -1;         //!< file offset of samples.data's '['; -1 when there is none
    qint64 dataEnd = -1;           //!< file offset just after its ']'; -1 when it never closes
    qint64 skeletonDataStart = -1; //!< offset of that '[' in the skeleton
    qint64 elements = 0;           //!< the elements of samples.data (rows)
    bool duplicate = false;        //!< the root's samples.data occurs twice
    bool readError = false;        //!< the file could not be read
};

//! Reads `file` from its current position to the end: the skeleton and where samples.data is.
//! Tracks only strings and nesting: the skeleton is checked by Qt's parser, samples.data by
//! readJsonRows().
JsonSamplesLocation locateJsonSamples(QIODevice &file);

//! A skeleton parse error's offset as an offset in the file.
qint64 fileOffset(const JsonSamplesLocation &where, qint64 skeletonOffset);

//! One element of samples.data.
struct JsonRow
{
    static constexpr int kMaxValues = 19;
    //! Its elements (-1 when it is not an array).
    int size = 0;
    //! The first element (0-based) that is not a finite number, -1 when all are.
    int firstBad = -1;
    //! The first kMaxValues numbers.
    std::array<double, kMaxValues> values{};
    //! When all elements are finite numbers: the canonical text of the row (docs/motion-format.md,
    //! "Checksum"): each value as "%.6f" without negative zero, joined by ',', then '\n'.
    std::string canonical;
};

//! Reads the array at [start, end) of `file` (samples.data, as located) strictly and gives each
//! element to `row` in order. On a breach of the JSON grammar, false with `error` (its offset in
//! the file and Qt's kind of error, so that it reads as Qt's parser would put it).
bool readJsonRows(QIODevice &file, qint64 start, qint64 end,
                  const std::function<void(const JsonRow &row)> &row, QJsonParseError *error);

//! The verifier's own canonical form of a sample value: printf "%.6f", "-0.000000" as "0.000000".
std::string canonicalSampleText(double value);

} // namespace bs::verify
