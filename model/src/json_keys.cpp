// Duplicated JSON keys (json_keys.h): one pass over the text, tracking strings and nesting only.
#include "json_keys.h"

#include <QByteArray>
#include <QJsonArray>
#include <QJsonDocument>

#include <deque>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

namespace bs::detail {

namespace {

struct Frame
{
    bool object = false;
    qsizetype index = 0;  //!< an array's current element
    std::string_view key; //!< an object's current key (decoded)
    std::unordered_set<std::string_view> keys;
};

QString pathOf(const std::vector<Frame> &frames, std::string_view last)
{
    QString path;
    for (const Frame &frame : frames) {
        if (!frame.object) {
            path += QStringLiteral("[%1]").arg(frame.index);
            continue;
        }
        if (&frame == &frames.back())
            break;
        if (!path.isEmpty())
            path += QLatin1Char('.');
        path += QString::fromUtf8(frame.key.data(), qsizetype(frame.key.size()));
    }
    if (!path.isEmpty())
        path += QLatin1Char('.');
    return path + QString::fromUtf8(last.data(), qsizetype(last.size()));
}

} // namespace

QString duplicateJsonKey(QByteArrayView json)
{
    std::vector<Frame> frames;
    std::deque<std::string> decoded; // keys with escapes, as Qt reads them
    bool expectKey = false;
    const char *const text = json.data();
    const qsizetype size = json.size();
    for (qsizetype i = 0; i < size; ++i) {
        const char c = text[i];
        if (c == '"') {
            const qsizetype start = i + 1;
            bool escaped = false;
            for (++i; i < size && text[i] != '"'; ++i) {
                if (text[i] == '\\') {
                    escaped = true;
                    ++i;
                }
            }
            if (!expectKey || frames.empty() || !frames.back().object)
                continue;
            expectKey = false;
            std::string_view key(text + start, std::size_t(i - start));
            if (escaped) {
                const QByteArray raw(key.data(), qsizetype(key.size()));
                const QJsonDocument doc = QJsonDocument::fromJson("[\"" + raw + "\"]");
                decoded.push_back(doc.array().at(0).toString().toStdString());
                key = decoded.back();
            }
            Frame &frame = frames.back();
            if (!frame.keys.insert(key).second)
                return pathOf(frames, key);
            frame.key = key;
        } else if (c == '{' || c == '[') {
            frames.push_back(Frame{c == '{', 0, {}, {}});
            expectKey = c == '{';
        } else if (c == '}' || c == ']') {
            if (!frames.empty())
                frames.pop_back();
        } else if (c == ',' && !frames.empty()) {
            if (frames.back().object)
                expectKey = true;
            else
                ++frames.back().index;
        }
    }
    return {};
}

} // namespace bs::detail
