// SHA-256 of long texts (the samples of motion files, 100 MB and more) by OpenSSL's libcrypto,
// which uses the processor's SHA instructions where it has them: about eight times
// QCryptographicHash on this project's machines. Private to the model library.
#pragma once

#include <QByteArray>
#include <QByteArrayView>

#include <memory>
#include <vector>

namespace bs::detail {

class Sha256
{
public:
    Sha256();
    ~Sha256();
    Sha256(const Sha256 &) = delete;
    Sha256 &operator=(const Sha256 &) = delete;

    //! Adds bytes; many small pieces cost little (they are gathered before hashing).
    void add(QByteArrayView bytes);
    //! The digest as lower-case hex; the hash is then spent.
    QByteArray hex();

private:
    void flush();

    struct Context;
    std::unique_ptr<Context> m_context;
    std::vector<char> m_pending;
};

} // namespace bs::detail
