#include "sha256.h"

#include <openssl/evp.h>

#include <stdexcept>

namespace bs::detail {

namespace {

constexpr std::size_t kGather = 64 * 1024;

} // namespace

struct Sha256::Context
{
    EVP_MD_CTX *ctx = EVP_MD_CTX_new();
    ~Context() { EVP_MD_CTX_free(ctx); }
};

Sha256::Sha256()
    : m_context(std::make_unique<Context>())
{
    if (!m_context->ctx || EVP_DigestInit_ex(m_context->ctx, EVP_sha256(), nullptr) != 1)
        throw std::runtime_error("OpenSSL cannot compute SHA-256");
    m_pending.reserve(kGather);
}

Sha256::~Sha256() = default;

void Sha256::add(QByteArrayView bytes)
{
    if (m_pending.size() + std::size_t(bytes.size()) > kGather)
        flush();
    if (std::size_t(bytes.size()) >= kGather) {
        EVP_DigestUpdate(m_context->ctx, bytes.data(), std::size_t(bytes.size()));
        return;
    }
    m_pending.insert(m_pending.end(), bytes.begin(), bytes.end());
}

void Sha256::flush()
{
    if (!m_pending.empty())
        EVP_DigestUpdate(m_context->ctx, m_pending.data(), m_pending.size());
    m_pending.clear();
}

QByteArray Sha256::hex()
{
    flush();
    unsigned char digest[EVP_MAX_MD_SIZE];
    unsigned int size = 0;
    EVP_DigestFinal_ex(m_context->ctx, digest, &size);
    return QByteArray(reinterpret_cast<const char *>(digest), int(size)).toHex();
}

} // namespace bs::detail
