// What the QML scene of PlatformView (platform_view.qml) shows, set from C++: the camera, the
// top plate's pose, the six legs and the meshes. Everything in the platform frame (x, y, z up)
// [mm]; one `changed` signal for all, since a new time changes most of it at once.
#pragma once

#include "platform_geometry.h"

#include <QObject>
#include <QQuaternion>
#include <QVariantList>
#include <QVector3D>

namespace bs::widgets {

class PlatformScene : public QObject
{
    Q_OBJECT
    Q_PROPERTY(QVector3D cameraPosition MEMBER cameraPosition NOTIFY changed)
    Q_PROPERTY(QQuaternion cameraRotation MEMBER cameraRotation NOTIFY changed)
    Q_PROPERTY(QVector3D topPosition MEMBER topPosition NOTIFY changed)
    Q_PROPERTY(QQuaternion topRotation MEMBER topRotation NOTIFY changed)
    //! Six maps: position, rotation, scale (of the built-in #Cylinder), colour, base, top.
    Q_PROPERTY(QVariantList legs MEMBER legs NOTIFY changed)
    Q_PROPERTY(QVector3D jointScale MEMBER jointScale NOTIFY changed)
    Q_PROPERTY(QVector3D deckSize MEMBER deckSize NOTIFY changed)
    Q_PROPERTY(float floorZ MEMBER floorZ NOTIFY changed)
    Q_PROPERTY(float floorSize MEMBER floorSize NOTIFY changed)
    Q_PROPERTY(bool hasSceneMesh MEMBER hasSceneMesh NOTIFY changed)
    Q_PROPERTY(QQuick3DGeometry *basePlate READ basePlateGeometry CONSTANT)
    Q_PROPERTY(QQuick3DGeometry *topPlate READ topPlateGeometry CONSTANT)
    Q_PROPERTY(QQuick3DGeometry *grid READ gridGeometry CONSTANT)
    Q_PROPERTY(QQuick3DGeometry *sceneMesh READ sceneMeshGeometry CONSTANT)

public:
    using QObject::QObject;

    QQuick3DGeometry *basePlateGeometry() { return &basePlate; }
    QQuick3DGeometry *topPlateGeometry() { return &topPlate; }
    QQuick3DGeometry *gridGeometry() { return &grid; }
    QQuick3DGeometry *sceneMeshGeometry() { return &sceneMesh; }

    QVector3D cameraPosition;
    QQuaternion cameraRotation;
    QVector3D topPosition;
    QQuaternion topRotation;
    QVariantList legs;
    QVector3D jointScale{1, 1, 1};
    QVector3D deckSize{100, 100, 10};
    float floorZ = 0;
    float floorSize = 4000;
    bool hasSceneMesh = false;
    PlatformGeometry basePlate;
    PlatformGeometry topPlate;
    PlatformGeometry grid;
    PlatformGeometry sceneMesh;

signals:
    void changed();
};

} // namespace bs::widgets
