// Duplicated keys in the JSON the model reads from outside (internal). Qt's parser keeps the last
// of two equal keys in an object silently, another reader may keep the first: a file that says two
// things is refused instead. The project reader and the motion verifier both ask here.
#pragma once

#include <QByteArrayView>
#include <QString>

namespace bs::detail {

//! The path of the first key that occurs twice in one object of `json`, as the readers' messages
//! name fields ("platform.velocity_limit_mm_s", "segments[2].name", "samples"); empty when every
//! key is unique. Keys compare as Qt reads them (escapes decoded). `json` must be a document Qt's
//! parser accepts (the scan follows only strings and nesting); linear in its size.
QString duplicateJsonKey(QByteArrayView json);

} // namespace bs::detail
