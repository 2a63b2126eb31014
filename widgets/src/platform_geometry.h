// The custom meshes of the 3D view (PlatformView): the base and top hexagons as flat-shaded
// slabs, the floor grid as lines and the scene's platform node mesh. Vertex layout: position,
// normal, colour (r g b a), all float.
#pragma once

#include <QQuick3DGeometry>
#include <QVector3D>

#include <array>
#include <vector>

namespace bs::widgets {

class PlatformGeometry : public QQuick3DGeometry
{
    Q_OBJECT

public:
    explicit PlatformGeometry(QQuick3DObject *parent = nullptr);

    //! Triangles; `colours` empty (white) or one per position.
    void setTriangles(const std::vector<QVector3D> &positions,
                      const std::vector<QVector3D> &normals, const std::vector<QVector3D> &colours,
                      const std::vector<quint32> &indices);
    //! Line segments, two positions each.
    void setLines(const std::vector<QVector3D> &positions);
    //! Nothing to draw.
    void setEmpty();
};

//! A slab over the convex polygon `outline` (counter-clockwise seen from +z, in the plane z = 0)
//! from z = bottom to z = top, flat-shaded, written to `geometry`.
void setSlab(PlatformGeometry &geometry, const std::array<QVector3D, 6> &outline, float bottom,
             float top);

//! Grid lines on z = `z`, `step` apart, over [-half, half] in x and y.
void setGrid(PlatformGeometry &geometry, float half, float step, float z);

} // namespace bs::widgets
