#include "platform_geometry.h"

#include <QByteArray>

#include <algorithm>
#include <cmath>
#include <limits>

namespace bs::widgets {

namespace {

constexpr int kFloats = 10; // position 3, normal 3, colour 4
constexpr int kStride = kFloats * int(sizeof(float));

} // namespace

PlatformGeometry::PlatformGeometry(QQuick3DObject *parent)
    : QQuick3DGeometry(parent)
{}

void PlatformGeometry::setTriangles(const std::vector<QVector3D> &positions,
                                    const std::vector<QVector3D> &normals,
                                    const std::vector<QVector3D> &colours,
                                    const std::vector<quint32> &indices)
{
    if (positions.empty() || indices.empty()) {
        setEmpty();
        return;
    }
    clear();
    QByteArray vertices(qsizetype(positions.size()) * kStride, Qt::Uninitialized);
    auto *out = reinterpret_cast<float *>(vertices.data());
    QVector3D lo(std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
                 std::numeric_limits<float>::max());
    QVector3D hi = -lo;
    for (std::size_t i = 0; i < positions.size(); ++i) {
        const QVector3D &p = positions[i];
        const QVector3D n = i < normals.size() ? normals[i] : QVector3D(0, 0, 1);
        const QVector3D c = i < colours.size() ? colours[i] : QVector3D(1, 1, 1);
        const float v[kFloats] = {p.x(), p.y(), p.z(), n.x(), n.y(),
                                  n.z(), c.x(), c.y(), c.z(), 1.0f};
        std::copy(v, v + kFloats, out + i * kFloats);
        lo = QVector3D(std::min(lo.x(), p.x()), std::min(lo.y(), p.y()), std::min(lo.z(), p.z()));
        hi = QVector3D(std::max(hi.x(), p.x()), std::max(hi.y(), p.y()), std::max(hi.z(), p.z()));
    }
    setVertexData(vertices);
    setIndexData(QByteArray(reinterpret_cast<const char *>(indices.data()),
                            qsizetype(indices.size() * sizeof(quint32))));
    setStride(kStride);
    setBounds(lo, hi);
    setPrimitiveType(PrimitiveType::Triangles);
    addAttribute(Attribute::PositionSemantic, 0, Attribute::F32Type);
    addAttribute(Attribute::NormalSemantic, 3 * sizeof(float), Attribute::F32Type);
    addAttribute(Attribute::ColorSemantic, 6 * sizeof(float), Attribute::F32Type);
    addAttribute(Attribute::IndexSemantic, 0, Attribute::U32Type);
    update();
}

void PlatformGeometry::setLines(const std::vector<QVector3D> &positions)
{
    std::vector<quint32> indices(positions.size());
    for (std::size_t i = 0; i < indices.size(); ++i)
        indices[i] = quint32(i);
    setTriangles(positions, {}, {}, indices);
    setPrimitiveType(PrimitiveType::Lines);
    update();
}

void PlatformGeometry::setEmpty()
{
    clear();
    setStride(kStride); // Qt Quick 3D divides the (empty) data by the stride
    update();
}

void setSlab(PlatformGeometry &geometry, const std::array<QVector3D, 6> &outline, float bottom,
             float top)
{
    std::vector<QVector3D> positions, normals;
    std::vector<quint32> indices;
    const auto face = [&](const std::vector<QVector3D> &corners, const QVector3D &normal) {
        const auto first = quint32(positions.size());
        for (const QVector3D &c : corners) {
            positions.push_back(c);
            normals.push_back(normal);
        }
        for (quint32 k = 1; k + 1 < corners.size(); ++k) // a fan: the faces are convex
            indices.insert(indices.end(), {first, first + k, first + k + 1});
    };
    std::vector<QVector3D> upper, lower;
    for (const QVector3D &p : outline)
        upper.emplace_back(p.x(), p.y(), top);
    for (auto p = outline.rbegin(); p != outline.rend(); ++p)
        lower.emplace_back(p->x(), p->y(), bottom);
    face(upper, QVector3D(0, 0, 1));
    face(lower, QVector3D(0, 0, -1));
    for (std::size_t i = 0; i < outline.size(); ++i) {
        const QVector3D a = outline[i], b = outline[(i + 1) % outline.size()];
        const QVector3D normal = QVector3D(b.y() - a.y(), a.x() - b.x(), 0).normalized();
        face({QVector3D(a.x(), a.y(), bottom), QVector3D(b.x(), b.y(), bottom),
              QVector3D(b.x(), b.y(), top), QVector3D(a.x(), a.y(), top)},
             normal);
    }
    geometry.setTriangles(positions, normals, {}, indices);
}

void setGrid(PlatformGeometry &geometry, float half, float step, float z)
{
    std::vector<QVector3D> lines;
    const int count = int(std::floor(half / step));
    for (int i = -count; i <= count; ++i) {
        const float u = float(i) * step;
        lines.insert(lines.end(), {QVector3D(u, -half, z), QVector3D(u, half, z),
                                   QVector3D(-half, u, z), QVector3D(half, u, z)});
    }
    geometry.setLines(lines);
}

} // namespace bs::widgets
